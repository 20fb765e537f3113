//! The control study of the report: every mode on every case, ratios and the verdict on the
//! goal computed from the same rows.

use kangaroo_experiments::{
    CONTROL_CASES, CONTROL_METRICS, ControlStudyConfig, PREVIEW_DISTANCES, PREVIEW_MODES, TUNED,
    control_study, tuned_models,
};
use kangaroo_report::{Block, control_csv as csv, control_section};
use kangaroo_sim::{Mode, Model};

#[test]
fn every_mode_on_every_case_with_ratios_and_an_honest_verdict() {
    let config = ControlStudyConfig {
        seeds: 1,
        duration_s: 0.6,
        band: "paper".into(),
        threads: 2,
    };
    let rows = control_study(&Model::default(), &config).unwrap();
    let previewed = PREVIEW_DISTANCES.len() * PREVIEW_MODES.len();
    let per_case = Mode::EVERY.len() + TUNED.len() + previewed;
    assert_eq!(rows.len(), CONTROL_CASES.len() * per_case);
    // Each case's rows together, the tuned ones and then the previewed ones last.
    for case in rows.chunks(per_case) {
        assert!(
            case.iter()
                .all(|r| (r.class, r.speed_kmh) == (case[0].class, case[0].speed_kmh))
        );
        let tuned = &case[Mode::EVERY.len()..Mode::EVERY.len() + TUNED.len()];
        assert!(tuned.iter().all(|r| r.tuned.is_some()));
        let ahead: Vec<f64> = case[per_case - previewed..]
            .iter()
            .map(|r| r.preview_m)
            .collect();
        let want: Vec<f64> = PREVIEW_DISTANCES
            .iter()
            .flat_map(|&d| PREVIEW_MODES.map(|_| d))
            .collect();
        assert_eq!(ahead, want);
        assert!(
            case[..per_case - previewed]
                .iter()
                .all(|r| r.preview_m == 0.0)
        );
    }
    let air = CONTROL_METRICS
        .iter()
        .position(|m| m.0 == "air_drawn_lps")
        .unwrap();
    for r in &rows {
        assert_eq!(r.failed, 0, "{:?}", r.mode);
        assert!(r.means[0].is_finite() && r.means[0] > 0.0);
        if r.mode == Mode::Passive {
            assert_eq!(r.means[air], 0.0);
        }
        if r.mode == Mode::Pid {
            assert!(r.means[air] > 0.0);
        }
    }
    // Faster is rougher on the same class.
    let wk = |class, speed, mode| {
        rows.iter()
            .find(|r| r.class == class && r.speed_kmh == speed && r.mode == mode && r.is_base())
            .unwrap()
            .means[0]
    };
    assert!(wk('D', 60.0, Mode::Passive) > wk('C', 60.0, Mode::Passive));

    let blocks = control_section(&rows, &config);
    let tables = blocks
        .iter()
        .filter(|b| matches!(b, Block::Table(..)))
        .count();
    // One table per case, then the paper's claim beside ours.
    assert_eq!(tables, CONTROL_CASES.len() + 1);
    let Some(Block::Table(claim_header, claim)) = blocks.last() else {
        panic!("the section ends with the paper's claim beside ours");
    };
    assert!(claim_header[2].starts_with("paper:"), "{claim_header:?}");
    // Fuzzy and PID on the three random-road cases of Table 7 (class C 90 is not in it); the
    // paper's ratio is its own Table 7's: class C 60 fuzzy 1.065 / 1.046.
    assert_eq!(claim.len(), 6, "{claim:?}");
    assert_eq!(claim[0][..3], ["class C, 60 km/h", "`fuzzy`", "+2 %"]);
    let Some(Block::List(verdicts)) = blocks.iter().rev().find(|b| matches!(b, Block::List(_)))
    else {
        panic!("the section has its verdicts");
    };
    // The verdict's best mode is the lowest Wk among the non-passive rows, tuned ones too.
    let best = rows
        .iter()
        .filter(|r| r.class == 'C' && r.speed_kmh == 60.0 && r.mode != Mode::Passive)
        .min_by(|a, b| a.means[0].total_cmp(&b.means[0]))
        .unwrap();
    let pct = 100.0 * (best.means[0] / wk('C', 60.0, Mode::Passive) - 1.0);
    let name = match (best.tuned, best.preview_m) {
        (Some(file), _) => format!("`{}`, tuned (`{file}`)", best.mode.name()),
        (None, d) if d > 0.0 => format!("`{}`, {d} m ahead", best.mode.name()),
        (None, _) => format!("`{}`", best.mode.name()),
    };
    let expect = format!("lowest Wk a_w {name}, {pct:+.0} %");
    assert!(
        verdicts[0].contains(&expect),
        "{} lacks {expect}",
        verdicts[0]
    );

    // The frontier distances: the passive runs, taken relative to themselves, sit where the
    // linear passive leg does; the LQR's linear point lies near the curve it is part of.
    for r in rows
        .iter()
        .filter(|r| r.mode == Mode::Passive && r.tuned.is_none())
    {
        assert!(
            (r.frontier_run - r.frontier_linear).abs() < 1e-9 && r.frontier_linear > 0.0,
            "{r:?}"
        );
    }
    for r in rows.iter().filter(|r| r.mode == Mode::Lqr) {
        assert!(r.frontier_linear.abs() < 0.1, "{r:?}");
        assert!(r.frontier_run.is_finite(), "{r:?}");
    }
    assert!(
        rows.iter()
            .filter(|r| r.mode == Mode::Fuzzy)
            .all(|r| r.frontier_linear.is_nan())
    );

    let text = csv(&rows);
    assert_eq!(text.lines().count(), rows.len() + 1);
    assert!(
        text.starts_with(
            "class,speed_kmh,mode,tuned_file,preview_m,failed_runs,body_acc_wk_rms_mps2"
        )
    );
}

/// A tuned row runs the tuned file's settings, integrated as the study's model is: the
/// study's solver, not the default model's.
#[test]
fn the_tuned_models_take_the_study_models_solver() {
    let mut study = Model::default();
    study.solver.step = 1e-3;
    assert_ne!(Model::default().solver, study.solver);
    let tuned = tuned_models(&study).unwrap();
    assert_eq!(tuned.len(), TUNED.len());
    for (mode, file, m) in &tuned {
        assert_eq!(m.solver, study.solver, "{file}");
        // The file's own keys are kept: the tuned model is not the study's.
        assert_ne!(*m, study, "{file} ({})", mode.name());
    }
}
