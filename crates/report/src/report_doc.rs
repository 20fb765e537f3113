//! The report's text: what was run, the tables beside the paper's, the figures, and why the
//! numbers differ.

use crate::document::Block;
use crate::report_tables as t;
use kangaroo_experiments::{ClaimCheck, FrequencyResponse, LEG, Reproduction, table6_options};

/// Drawn figures: (file stem, caption, SVG text).
pub type Figures = Vec<(String, String, String)>;

fn figure(figs: &Figures, stem: &str) -> Option<Block> {
    figs.iter()
        .find(|f| f.0 == stem)
        .map(|f| Block::Figure(f.0.clone(), f.1.clone(), f.2.clone()))
}

/// The animation among `figs` (stem `animation`), if the reproduction made one.
fn animation(figs: &Figures) -> Option<Block> {
    figs.iter()
        .find(|f| f.0 == "animation")
        .map(|f| Block::Animation(f.0.clone(), f.1.clone(), f.2.clone()))
}

fn para(s: impl Into<String>) -> Block {
    Block::Para(s.into())
}

/// Largest |ours/paper − 1| of the random rows of Table 6 in `band`, displacement and
/// acceleration RMS, and the range of ours/paper.
fn table6_agreement(rep: &Reproduction, band: &str) -> (f64, f64, f64) {
    let mut ratios = Vec::new();
    for r in rep.table6.iter().filter(|r| r.band == band) {
        ratios.extend(r.paper_z[2].map(|p| r.z[2] / p));
        ratios.extend(r.paper_a[2].map(|p| r.a[2] / p));
    }
    let worst = ratios.iter().fold(0.0f64, |w, x| w.max((x - 1.0).abs()));
    let lo = ratios.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = ratios.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (worst, lo, hi)
}

/// Where Table 7 still disagrees on the reproduction's band, with the measured cause.
fn failures(rep: &Reproduction) -> Vec<String> {
    let mut out = Vec::new();
    let passive = |key: &str| {
        rep.table7
            .iter()
            .find(|r| r.model == LEG && r.case == key && r.mode == "passive")
    };
    let mut acc = Vec::new();
    let mut disp = Vec::new();
    let mut share = f64::NAN;
    let mut paper_decrease = Vec::new();
    for lin in &rep.linear {
        let Some(r) = passive(&lin.case).filter(|r| r.band == primary_band(rep)) else {
            continue;
        };
        let Some(p) = r.paper.as_ref() else { continue };
        let name = format!("{} {} km/h", r.road, r.speed_kmh);
        acc.push(format!(
            "{name}: simulated {} m/s², linearised leg {} m/s², paper {} m/s²; joint angles \
             beyond Table 5 {:.1} % of the time (deepest {:.1}°), {:.1} stop contacts per record",
            t::pm(r.a[2], r.a_sd[2], r.records),
            t::num(lin.body_acc_rms),
            t::paper(p.a[2]),
            100.0 * r.beyond_limits,
            r.max_beyond_deg,
            r.stop_contacts as f64 / r.records.max(1) as f64
        ));
        disp.push(format!(
            "{name}: simulated {} m, linearised leg {} m, paper {} m",
            t::pm(r.z[2], r.z_sd[2], r.records),
            t::num(lin.body_z_rms),
            t::paper(p.z[2])
        ));
        share = lin.amplified_share;
        paper_decrease.extend(p.z[3]);
    }
    let lo = paper_decrease.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = paper_decrease
        .iter()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    let body_hz = rep
        .baseline
        .leg_modes
        .first()
        .map_or(f64::NAN, |m| m.frequency_hz);
    if !acc.is_empty() {
        out.push(format!(
            "Body acceleration on the random roads, passive (the linearised leg is the exact \
             linear response integrated over the road's spectrum, `linear.json`). Where the \
             simulation departs from the linearised leg, the joint angles leave the Table 5 \
             travel range and the leg rides its bump stops: {}.",
            acc.join("; ")
        ));
        out.push(format!(
            "Body displacement RMS, passive: {}. {:.0} % of the road's displacement variance \
             lies where the linear transmissibility |T| is at least 1 (below ≈ √2 × the {:.2} Hz \
             body mode), so a linear suspension keeps at least √{:.2} = {:.2} of the road's \
             displacement RMS: a decrease of at most {:.0} %, against the paper's {lo:.0}–{hi:.0} %. No \
             band and no suspension with a body mode near 1 Hz reaches the paper's values, so \
             its displacement statistic must be defined otherwise (for instance about a moving \
             mean, or high-pass filtered); ours is the body height from static equilibrium.",
            disp.join("; "),
            100.0 * share,
            body_hz,
            share,
            share.sqrt(),
            100.0 * (1.0 - share.sqrt())
        ));
    }
    out
}

/// The name of the reproduction's band reading.
fn primary_band(rep: &Reproduction) -> &'static str {
    rep.config.bands.first().map_or("", |b| b.name())
}

/// Why our numbers and the paper's differ, with the numbers that show it.
fn discussion(rep: &Reproduction) -> Vec<String> {
    let r = &rep.response;
    let qc_err = FrequencyResponse::worst_relative_error(&r.baseline, &r.baseline_exact);
    let leg_err = FrequencyResponse::worst_relative_error(&r.leg[0], &r.leg_exact);
    let low = |m: usize| FrequencyResponse::band_mean(&r.leg[m], 0.0, 1.0, |p| p.body_acc);
    let agree = table6_agreement(rep, primary_band(rep));
    let mut roads = format!(
        "Road generation. The paper does not say how its random roads were made. The reproduction \
         reads them as the ISO 8608 spectrum of the class limited to `band={1}` ({0}, Fig. 13's \
         frequency range, not a fitted parameter): the seed means of our \
         Table 6 random RMS values are within {2:.1} % of the paper's (ours/paper {3:.3}–{4:.3}).",
        rep.config
            .bands
            .first()
            .map_or(String::new(), |b| b.describe()),
        primary_band(rep),
        100.0 * agree.0,
        agree.1,
        agree.2,
    );
    for b in rep.config.bands.iter().skip(1) {
        let (_, lo, hi) = table6_agreement(rep, b.name());
        roads.push_str(&format!(
            " Beside it, `band={}` ({}) gives {lo:.2}–{hi:.2}× the paper's RMS; it is run in {} \
             mode.",
            b.name(),
            b.describe(),
            rep.config
                .beside_modes
                .iter()
                .map(|m| m.name())
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    let mut out = vec![roads];
    out.extend(failures(rep));
    out.extend([
        "Event shapes and record length. The bump, pothole and steps are raised cosines sized to give \
         Table 6's ±0.1 m and ±80 m/s² at 36 km/h; the paper gives neither their shape nor its \
         record length, and an event's RMS depends on the record length. The paper's step RMS \
         (0.0004–0.0041 m) cannot be the RMS of a body displacement that settles at ±0.1 m over any \
         record of more than a few milliseconds, so its definition or record differs from ours."
            .into(),
        "Unknown parameters. The tyre (mass 40 kg, 200 kN/m, 500 N·s/m), the rod inertias and the \
         bump-stop stiffness are not in the paper; ours are documented in the model file. They set \
         the wheel mode (9.4 Hz) and the peaks under the impulse."
            .into(),
        "Model variant. The paper's Eq. 2 coordinates give a leg that folds under its load (see \
         `kangaroo modes --all`); we hold the body on a vertical guide and fix rod 1 to a vertically \
         guided wheel carrier, the reading that is statically stable. The paper's Adams model is not \
         published, so its constraints may differ."
            .into(),
        format!(
            "Controllers. The fuzzy and PID controllers follow sections 4.2 and 4.3, but the paper's \
             scaling, the realisation of force commands by the muscles and the Simulink co-simulation \
             step are not fully given. Below 1 Hz our fuzzy controller raises the mean body-acceleration \
             transmissibility to {:.2} (passive {:.2}, PID {:.2}): it drives the body by itself while \
             the road's acceleration is tiny, whereas the paper finds both controllers equivalent to \
             passive there.",
            low(1),
            low(0),
            low(2)
        ),
        format!(
            "Frequency response method ({}). {} The ratios are the RMS of body acceleration over \
             that of road acceleration (H_a) and the RMS of suspension deflection over that of road \
             displacement (H_d). Against the exact linearised responses the swept passive curves \
             differ by at most {:.2} % (quarter car) and {:.2} % (leg, whose geometry is not linear \
             at 1 cm).",
            rep.config.sweep.method.name(),
            match rep.config.sweep.method {
                kangaroo_experiments::SweepMethod::Paper => format!(
                    "The paper's procedure: each frequency simulates {:.2} s (the dropped \
                     transient, {} time constants of the slowest mode) and then K = {} periods.",
                    r.settle_s[0],
                    rep.config.sweep.settle_time_constants,
                    rep.config.sweep.measure_periods
                ),
                kangaroo_experiments::SweepMethod::Steady => format!(
                    "The passive leg and the quarter car start each frequency in their linearised \
                     periodic steady state, the controlled leg at rest measured after the paper's \
                     {:.2} s transient; each runs period by period until the RMS has converged \
                     (estimated remaining change below {}), at most as long as the paper's \
                     procedure (`--sweep paper`), whose K = {} periods measure a run that does not \
                     converge.",
                    r.settle_s[0],
                    rep.config.sweep.tolerance,
                    rep.config.sweep.measure_periods
                ),
            },
            100.0 * qc_err,
            100.0 * leg_err
        ),
    ]);
    out
}

/// The whole report.
pub fn document(rep: &Reproduction, figs: &Figures, checks: &[ClaimCheck]) -> Vec<Block> {
    let mut b = vec![
        Block::Heading(1, "Reproduction of the paper's section 5".into()),
        Block::Findings(crate::findings::findings(rep, checks)),
    ];
    if rep.config.quick {
        b.push(para(format!(
            "{}. Table 6 keeps its one definition.",
            rep.config.describe()
        )));
    }
    b.extend([

        para(format!(
            "Generated by `kangaroo reproduce`. {} simulations in {:.2} s (wall, {} threads), the \
             model's own parameters with the solver of the reproduction ({:?}, step {} s, controller \
             period {} s). Values labelled \"paper\" are transcribed from the paper \
             (`data/paper/`) and are reference columns only: nothing is fitted to them.",
            rep.jobs,
            rep.wall_time_s,
            rep.config.threads.map_or("all".into(), |n| n.to_string()),
            rep.model.solver.method,
            rep.model.solver.step,
            rep.model.control.sample_period
        )),
        Block::Heading(2, "Table 6: road excitations (ours / paper)".into()),
        para(format!(
            "One definition, the same in `kangaroo road --table6` and in every report, quick or \
             not: {}. \"expected\" is the closed-form RMS of the band (docs/model.md); min and \
             max are the means of each record's extremes.",
            table6_options(&rep.config).records()
        )),
        t::table6(rep),
        Block::Heading(2, "Table 7: body dynamic displacement".into()),
        para(format!(
            "{}. Random rows: mean ± standard deviation over the seeds of each record's \
             statistics; Fig. 12 shows seed {}. Decrease: 100 (1 − RMS(body)/RMS(road)). Impulse \
             and step pool the bump and the pothole, the rising and the falling step, as Table 6 \
             gives them together as ±0.1 m. Time beyond Table 5: share of the time some joint \
             angle θ1…θ3 is past its travel limit, i.e. on a bump stop.",
            rep.config.describe(),
            rep.config.seed
        )),
        t::table7(rep, false),
        Block::Heading(2, "Table 7: body acceleration".into()),
        t::table7(rep, true),
        Block::Heading(2, "Baseline: a conventional quarter car".into()),
        para(
            "A two-mass quarter car with the leg's sprung mass, wheel and tyre, its spring and damper solved so that its body mode has the frequency and damping ratio of the leg's first mode. Passive in every case; ratios below 1 favour the leg.",
        ),
        t::baseline_tuning(rep),
        t::baseline_comparison(rep),
    ]);
    b.extend(figure(figs, "baseline"));
    b.push(Block::Heading(
        2,
        "Ride comfort, road holding and working space".into(),
    ));
    b.push(para(
        "Every case, mode and the quarter car: ISO 2631-1 frequency-weighted body acceleration (Wk), MTVV, VDV, crest factor and Annex C comfort band; dynamic tyre load RMS as a fraction of the static load; time off the ground; suspension deflection; damper power and compressed air used (free air, per second). Accumulated at every controller sample; `metrics.csv` has every metric.",
    ));
    b.push(crate::metrics_table::table(rep));
    b.push(Block::Heading(2, "Fig. 12: time histories".into()));
    b.extend(figure(figs, "fig12"));
    if let Some(a) = animation(figs) {
        b.push(Block::Heading(2, "The leg in the pothole, animated".into()));
        b.push(para("The leg to scale on the recorded road, moved by the model's kinematics from the recorded coordinates (`kangaroo animate` draws any `simulate` run so). Solid lines: each spring and damper, coloured by its tension; dashed beside them: the muscles, coloured by their pressure; a red ring: a bump stop in contact; the cursor on the body acceleration runs with the leg."));
        b.push(a);
    }
    b.push(Block::Heading(2, "Fig. 13: frequency response".into()));
    b.extend(figure(figs, "fig13"));
    b.push(Block::Heading(
        2,
        "What the paper says about its figures, and ours".into(),
    ));
    b.push(para("The figures are not in the paper's text, so only its statements about them can be compared."));
    b.push(t::claims(checks));
    if !rep.control.is_empty() {
        let cfg = kangaroo_experiments::control_config(&rep.config);
        b.extend(crate::control_section::control_section(&rep.control, &cfg));
        if let Some(p) = &rep.pneumatics {
            b.extend(crate::pneumatics_section::section(
                p,
                &rep.control,
                rep.model.pam.dynamics.name(),
                &cfg,
                figure(figs, "comfort_per_watt"),
            ));
        }
    }
    if let (Some(reach), Ok(paper)) = (&rep.reach, kangaroo_experiments::paper_table7()) {
        let cells = kangaroo_experiments::cells(reach, &paper);
        b.extend(crate::reachability_section::section(reach, &cells));
    }
    b.push(Block::Heading(2, "Why the numbers differ".into()));
    b.push(Block::List(discussion(rep)));
    if let Some(p) = &rep.provenance {
        b.push(Block::Heading(2, "Provenance".into()));
        b.push(Block::List(vec![
            format!("tool: {}", p.tool),
            format!(
                "commit: {}",
                p.git_commit.as_deref().unwrap_or("not known to this build")
            ),
            format!("command line: `{}`", p.command_line.join(" ")),
            format!("date (UTC): {}", p.date_utc),
            format!("model fingerprint: `{}`", p.model_fingerprint),
        ]));
    }
    b.push(Block::Heading(2, "Timing".into()));
    b.push(Block::Table(
        vec!["jobs".into(), "computation [s], summed over threads".into()],
        rep.timing
            .iter()
            .map(|(g, s)| vec![g.clone(), format!("{s:.2}")])
            .collect(),
    ));
    b
}
