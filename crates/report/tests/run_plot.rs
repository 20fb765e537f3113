//! `kangaroo plot`: a `simulate` trajectory reads back to the same channels, a passive run has
//! no muscle panels and an active one has them, and a bad file is an input error naming it.

use kangaroo_report::run_plot::{read_trajectory, run_panels, write_run_plot};
use kangaroo_road::RoadSpec;
use kangaroo_sim::{Mode, Model, Scenario, run_mode};

#[test]
fn a_simulate_trajectory_plots_with_muscle_panels_only_when_active() {
    let dir = std::env::temp_dir().join(format!("kangaroo-run-plot-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let scenario = Scenario {
        road: RoadSpec::parse("bump").unwrap(),
        duration: 1.0,
        ..Scenario::default()
    };
    for (mode, panels) in [(Mode::Passive, 7), (Mode::Pid, 9)] {
        let out = run_mode(&Model::default(), &scenario, mode).unwrap();
        let path = dir.join("trajectory.csv");
        let mut bytes = Vec::new();
        out.trajectory.write_csv(&mut bytes).unwrap();
        std::fs::write(&path, bytes).unwrap();
        let ch = read_trajectory(&path).unwrap();
        // The CSV holds 12 significant digits (`kangaroo_sim::output::rounded`).
        let want = out.trajectory.channel("body_acc_mps2").unwrap();
        assert_eq!(ch["body_acc_mps2"].len(), want.len());
        for (a, b) in ch["body_acc_mps2"].iter().zip(&want) {
            assert!((a - b).abs() <= 5e-12 * b.abs(), "{a} read back for {b}");
        }
        assert_eq!(run_panels(&ch).len(), panels, "{}", mode.name());
        let files = write_run_plot(&dir, &ch).unwrap();
        assert!(files.iter().all(|f| f.exists()));
    }
    std::fs::write(dir.join("trajectory.csv"), "t_s,x\n0,zero\n").unwrap();
    let e = read_trajectory(&dir.join("trajectory.csv"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("DIR") && e.contains("`zero` is not a number"),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
