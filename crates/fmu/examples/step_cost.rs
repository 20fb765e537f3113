//! What the FMU costs per simulated second through its C functions, as a host calls them:
//! set the three road inputs, step 1 ms, get two outputs, for the passive leg on a sine road.
//!
//! `cargo run --release -p kangaroo-fmu --example step_cost -- 10` (simulated seconds).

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
    let text = Model::default().to_toml();
    std::fs::write(dir.join("model.toml"), &text).expect("resources/model.toml");
    let vars = variables(&Model::default()).expect("the paper model's variables");
    let vr = |n: &str| vars.list.iter().find(|v| v.name == n).expect(n).vr;
    let road = [vr("road_z_m"), vr("road_vz_mps"), vr("road_acc_mps2")];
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
        fmi3::fmi3SetInt64(inst, &vr("actuation"), 1, &1, 1);
        fmi3::fmi3EnterInitializationMode(inst, false, 0.0, 0.0, false, 0.0);
        fmi3::fmi3ExitInitializationMode(inst);
        let start = Instant::now();
        let mut out = [0.0; 2];
        let (mut e, mut term, mut early, mut last) = (false, false, false, 0.0);
        for k in 0..steps {
            let t = k as f64 * h;
            let r = [
                a * (w * t).sin(),
                a * w * (w * t).cos(),
                -a * w * w * (w * t).sin(),
            ];
            fmi3::fmi3SetFloat64(inst, road.as_ptr(), 3, r.as_ptr(), 3);
            fmi3::fmi3GetFloat64(inst, outs.as_ptr(), 2, out.as_mut_ptr(), 2);
            let s = fmi3::fmi3DoStep(inst, t, h, true, &mut e, &mut term, &mut early, &mut last);
            assert_eq!(s, 0, "step {k} failed");
        }
        let wall = start.elapsed().as_secs_f64();
        fmi3::fmi3FreeInstance(inst);
        println!(
            "{steps} steps of 1 ms: {wall:.3} s wall, {:.4} s per simulated second, {:.2} µs per step (set 3, get 2, step)",
            wall / duration,
            1e6 * wall / steps as f64
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
