//! What the FMU costs per simulated second through its C functions, as a host calls them:
//! set the road inputs, step 1 ms, get two outputs, for the passive leg on a sine road, or
//! the passive half car (`half-car`: both wheels' roads, the rear's a wheelbase behind at
//! 36 km/h, zero commands).
//!
//! `cargo run --release -p kangaroo-fmu --example step_cost -- 10 [half-car]` (simulated
//! seconds).

use kangaroo_fmu::fmi3;
use kangaroo_fmu::instantiation_token;
use kangaroo_fmu::variables;
use kangaroo_sim::Model;
use std::ffi::CString;
use std::time::Instant;

fn main() {
    let duration: f64 = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(10.0);
    let dir = std::env::temp_dir().join(format!("kangaroo-fmu-cost-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temporary directory");
    let half_car = std::env::args().nth(2).as_deref() == Some("half-car");
    let model = Model::resolve_vehicle(None, &[], half_car).expect("the embedded model");
    let text = model.to_toml();
    std::fs::write(dir.join("model.toml"), &text).expect("resources/model.toml");
    let vars = variables(&model).expect("the embedded model's variables");
    let vr = |n: &str| vars.list.iter().find(|v| v.name == n).expect(n).vr;
    let names: &[&str] = match half_car {
        false => &["road_z_m", "road_vz_mps", "road_acc_mps2"],
        true => &kangaroo_fmu::VEHICLE_ROAD_INPUTS,
    };
    let road: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    let lead = model.vehicle.as_ref().map_or(0.0, |v| v.wheelbase_m / 10.0);
    let outs = [vr("body_z_m"), vr("body_acc_mps2")];
    let (path, token) = (
        CString::new(dir.display().to_string()).expect("path"),
        CString::new(instantiation_token(&text)).expect("token"),
    );
    let (h, w, a) = (1e-3, 2.0 * std::f64::consts::PI * 1.5, 0.01);
    let steps = (duration / h).round() as usize;
    // SAFETY: the calls follow the FMI 3.0 standard's sequence with valid arguments.
    unsafe {
        let inst = fmi3::fmi3InstantiateCoSimulation(
            c"cost".as_ptr(),
            token.as_ptr(),
            path.as_ptr(),
            false,
            false,
            false,
            false,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            None,
            std::ptr::null_mut(),
        );
        assert!(!inst.is_null(), "instantiation failed");
        if !half_car {
            fmi3::fmi3SetInt64(inst, &vr("actuation"), 1, &1, 1);
        }
        fmi3::fmi3EnterInitializationMode(inst, false, 0.0, 0.0, false, 0.0);
        fmi3::fmi3ExitInitializationMode(inst);
        let start = Instant::now();
        let mut out = [0.0; 2];
        let (mut e, mut term, mut early, mut last) = (false, false, false, 0.0);
        for k in 0..steps {
            let t = k as f64 * h;
            let wheel = |t: f64| {
                let on = if t >= 0.0 { 1.0 } else { 0.0 };
                [
                    on * a * (w * t).sin(),
                    on * a * w * (w * t).cos(),
                    -on * a * w * w * (w * t).sin(),
                ]
            };
            let (f, r) = (wheel(t), wheel(t - lead));
            let values = [f[0], f[1], f[2], r[0], r[1], r[2]];
            fmi3::fmi3SetFloat64(inst, road.as_ptr(), road.len(), values.as_ptr(), road.len());
            fmi3::fmi3GetFloat64(inst, outs.as_ptr(), 2, out.as_mut_ptr(), 2);
            let s = fmi3::fmi3DoStep(inst, t, h, true, &mut e, &mut term, &mut early, &mut last);
            assert_eq!(s, 0, "step {k} failed");
        }
        let wall = start.elapsed().as_secs_f64();
        fmi3::fmi3FreeInstance(inst);
        println!(
            "{steps} steps of 1 ms: {wall:.3} s wall, {:.4} s per simulated second, {:.2} µs per step (set {}, get 2, step)",
            wall / duration,
            1e6 * wall / steps as f64,
            road.len()
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
