//! Same seed → the same road bit for bit (also from another thread); different seed → another road.

use kangaroo_road::{Road, RoadSpec};

fn bits(spec: &str) -> Vec<u64> {
    let road = RoadSpec::parse(spec).unwrap().build_for(16.0, 5.0).unwrap();
    (0..5000)
        .flat_map(|k| {
            let s = road.sample(k as f64 * 1e-3);
            [s.z.to_bits(), s.vz.to_bits(), s.az.to_bits()]
        })
        .collect()
}

#[test]
fn same_seed_same_bytes_different_seed_different_road() {
    for method in ["harmonic", "filtered"] {
        let a = bits(&format!("iso8608:class=C,method={method},seed=42"));
        let b = bits(&format!("iso8608:class=C,method={method},seed=42"));
        let spec = format!("iso8608:class=C,method={method},seed=42");
        let c = std::thread::spawn(move || bits(&spec)).join().unwrap();
        let d = bits(&format!("iso8608:class=C,method={method},seed=43"));
        assert_eq!(a, b, "{method}");
        assert_eq!(a, c, "{method} from another thread");
        assert_ne!(a, d, "{method}");
        let differing = a.iter().zip(&d).filter(|(x, y)| x != y).count();
        assert!(
            differing > a.len() * 9 / 10,
            "{method}: only {differing} samples differ"
        );
    }
}
