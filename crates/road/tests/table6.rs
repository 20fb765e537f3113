//! Table 6: the embedded paper values parse, match our case list, and our event rows reproduce
//! the paper's ±0.1 m and ±80 m/s².

use kangaroo_road::{IsoMethod, Table6Options, paper_table6, table6_cases, table6_comparison};

#[test]
fn paper_table_matches_our_case_list() {
    let paper = paper_table6().unwrap();
    let cases = table6_cases();
    assert_eq!(paper.len(), 5);
    for (p, c) in paper.iter().zip(&cases) {
        assert_eq!(p.road, c.label);
        assert_eq!(p.speed_kmh, c.speed_kmh);
    }
    assert_eq!(paper[2].z, [Some(-0.0189), Some(0.0225), Some(0.0093)]);
    assert_eq!(paper[0].a, [Some(-80.0), Some(80.0), None]);
}

#[test]
fn event_rows_reproduce_the_paper_and_random_rows_scale_with_class() {
    for method in [IsoMethod::Harmonic, IsoMethod::Filtered] {
        let rows = table6_comparison(&Table6Options {
            method,
            ..Table6Options::default()
        })
        .unwrap();
        for row in &rows[..2] {
            let o = &row.ours;
            assert!(
                (o.z[0] + 0.1).abs() < 1e-4 && (o.z[1] - 0.1).abs() < 1e-4,
                "{:?}",
                o
            );
            assert!(
                (o.a[0] + 80.0).abs() < 0.1 && (o.a[1] - 80.0).abs() < 0.1,
                "{:?}",
                o
            );
        }
        // Same seed and speed: class D is class C scaled by √(1024/256) = 2.
        let ratio = rows[3].ours.z[2] / rows[2].ours.z[2];
        assert!((ratio - 2.0).abs() < 1e-9, "{method:?}: {ratio}");
    }
}
