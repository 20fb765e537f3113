//! `kangaroo response` end to end: its files, and bad flags refused with exit code 2 and a
//! message naming the flag, before anything is simulated or written.

mod common;
use common::kangaroo;

#[test]
fn response_writes_a_csv_per_system_with_the_exact_response_beside_the_linear_ones() {
    let dir = std::env::temp_dir().join(format!("kangaroo-response-{}", std::process::id()));
    let out = kangaroo(&[
        "response",
        "--systems",
        "passive,pid,quarter-car",
        "--freqs",
        "0.8,3,12",
        "--quiet",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let read = |name: &str| std::fs::read_to_string(dir.join(name)).unwrap();
    let passive = read("response_passive.csv");
    let header = passive.lines().next().unwrap();
    assert_eq!(
        header,
        "f_hz,h_a,h_d,h_z,tyre_load_n_per_m,simulated_s,h_a_exact,h_d_exact,h_z_exact,\
         tyre_load_exact_n_per_m"
    );
    assert_eq!(passive.lines().count(), 4);
    // PID is not linear: no exact columns.
    let pid = read("response_pid.csv");
    assert_eq!(
        pid.lines().next().unwrap(),
        "f_hz,h_a,h_d,h_z,tyre_load_n_per_m,simulated_s"
    );
    assert!(read("response_quarter_car.csv").contains("h_a_exact"));
    let json: serde_json::Value = serde_json::from_str(&read("response.json")).unwrap();
    assert_eq!(json["systems"].as_array().unwrap().len(), 3);
    assert_eq!(json["method"], "steady");
    for f in ["response.svg", "response.png"] {
        assert!(std::fs::metadata(dir.join(f)).unwrap().len() > 1000, "{f}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_response_flags_exit_with_code_2_and_name_the_flag() {
    let dir = std::env::temp_dir().join(format!("kangaroo-response-bad-{}", std::process::id()));
    let out_dir = dir.to_str().unwrap();
    for (args, flag) in [
        (vec!["--amplitude", "-0.01"], "--amplitude"),
        (vec!["--amplitude", "1"], "--amplitude"),
        (vec!["--f-min", "0"], "--f-min"),
        (vec!["--f-min", "5", "--f-max", "1"], "--f-min"),
        (vec!["--points", "0"], "--points"),
        (
            vec!["--f-min", "1", "--f-max", "2", "--points", "1"],
            "--points",
        ),
        (vec!["--f-max", "1000"], "--f-max"),
        (vec!["--freqs", "1,x"], "--freqs"),
        (vec!["--freqs", "-2"], "--freqs"),
        (vec!["--systems", "passive,skyhok"], "--systems"),
        (vec!["--systems", "pid,pid"], "--systems"),
        (vec!["--threads", "-1"], "--threads"),
    ] {
        let mut all = vec!["response", "--quiet", "--out", out_dir];
        all.extend(&args);
        let out = kangaroo(&all);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(flag), "{args:?}: {err}");
    }
    assert!(!dir.exists(), "a refused run wrote its output directory");
}
