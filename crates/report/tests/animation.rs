//! `kangaroo animate`'s SVG: well-formed XML without script, one value per frame in every
//! animation on one clock, the stop rings lit only in a run with a stop contact, the road
//! moving at the run's speed, and options out of range refused naming their flag.

use kangaroo_report::{AnimatedRun, AnimationOptions, animation};
use kangaroo_road::RoadSpec;
use kangaroo_sim::{Mode, Model, Scenario, run_mode};

fn run_of(road: &str, duration: f64) -> AnimatedRun {
    let model = Model::default();
    let scenario = Scenario {
        road: RoadSpec::parse(road).unwrap(),
        duration,
        ..Scenario::default()
    };
    let out = run_mode(&model, &scenario, Mode::Passive).unwrap();
    AnimatedRun::of_trajectory(&model, scenario.speed_kmh, &out.trajectory, road).unwrap()
}

/// Checks that `text` is well-formed XML: every element closed in order, attributes quoted,
/// no `<` or bare `&` in text. Returns the element names in document order.
fn elements(text: &str) -> Vec<String> {
    let mut stack: Vec<String> = Vec::new();
    let mut names = Vec::new();
    let mut rest = text;
    while let Some(open) = rest.find('<') {
        let between = &rest[..open];
        for (i, _) in between.match_indices('&') {
            let entity = &between[i..];
            assert!(
                ["&amp;", "&lt;", "&gt;", "&quot;"]
                    .iter()
                    .any(|e| entity.starts_with(e)),
                "bare & in {between:?}"
            );
        }
        let close = rest[open..].find('>').expect("a tag is closed") + open;
        let tag = &rest[open + 1..close];
        assert!(!tag.contains('<'), "`<` inside a tag: {tag}");
        assert_eq!(tag.matches('"').count() % 2, 0, "unbalanced quotes: {tag}");
        if let Some(name) = tag.strip_prefix('/') {
            assert_eq!(stack.pop().as_deref(), Some(name.trim()), "closing {name}");
        } else {
            let name: String = tag
                .chars()
                .take_while(|c| !c.is_whitespace() && *c != '/')
                .collect();
            names.push(name.clone());
            if !tag.ends_with('/') {
                stack.push(name);
            }
        }
        rest = &rest[close + 1..];
    }
    assert!(stack.is_empty(), "unclosed: {stack:?}");
    assert!(rest.trim().is_empty());
    names
}

/// The `values` lists of every `<animate>`: their length, whether discrete, the list.
fn animations(svg: &str) -> Vec<(usize, bool, String)> {
    svg.split("<animate ")
        .skip(1)
        .map(|a| {
            let head = &a[..a.find("/>").unwrap()];
            let values = head.split("values=\"").nth(1).unwrap();
            let values = &values[..values.find('"').unwrap()];
            let discrete = head.contains("calcMode=\"discrete\"");
            (values.split(';').count(), discrete, values.to_string())
        })
        .collect()
}

#[test]
fn a_pothole_run_animates_every_frame_and_lights_the_stop() {
    let run = run_of("pothole", 1.5);
    let a = animation(&run, &AnimationOptions::default()).unwrap();
    let names = elements(&a.svg);
    assert_eq!(names[0], "svg");
    assert!(!a.svg.contains("<script") && !a.svg.contains("javascript"));
    // 1.5 s of 1 ms rows at 30 fps: a frame every 33 rows, rows 0, 33, …, 1485.
    assert_eq!(a.frames, 46);
    assert!((a.step_s - 0.033).abs() < 1e-12);
    let anims = animations(&a.svg);
    assert!(anims.len() > 20, "{}", anims.len());
    for (n, discrete, values) in &anims {
        // Positions through every frame, colours and lights per interval between frames, the
        // time cursor from the plot's left edge to its right.
        if values == "700;940" {
            continue;
        }
        assert_eq!(
            *n,
            if *discrete { a.frames - 1 } else { a.frames },
            "{values}"
        );
    }
    assert_eq!(anims.iter().filter(|a| a.2 == "700;940").count(), 2);
    // Every animation runs on one clock.
    let durs: Vec<&str> = a
        .svg
        .split("dur=\"")
        .skip(1)
        .map(|d| &d[..d.find('"').unwrap()])
        .collect();
    assert!(durs.iter().all(|d| *d == "1.485s"), "{durs:?}");
    assert!(a.contact_frames > 0);
    assert!(
        a.svg.contains("attributeName=\"opacity\""),
        "a stop ring lights"
    );
    // The road slides by v·T: 10 m/s over 1.485 s, at the picture's scale.
    assert!(a.svg.contains("type=\"translate\""));
    assert!(names.iter().any(|n| n == "animateTransform"));
}

#[test]
fn a_flat_road_lights_no_stop_and_moves_nothing_but_road_and_cursor() {
    let run = run_of("flat", 1.0);
    let a = animation(&run, &AnimationOptions::default()).unwrap();
    elements(&a.svg);
    assert_eq!(a.contact_frames, 0);
    assert!(!a.svg.contains("attributeName=\"opacity\""));
    // At rest only the time cursor moves (its two ends) and the road slides.
    assert_eq!(animations(&a.svg).len(), 2, "{}", a.svg);
}

#[test]
fn options_out_of_range_name_their_flag() {
    let run = run_of("bump", 1.0);
    let cases = [
        (
            AnimationOptions {
                fps: 0.0,
                ..Default::default()
            },
            "--fps",
        ),
        (
            AnimationOptions {
                fps: f64::NAN,
                ..Default::default()
            },
            "--fps",
        ),
        (
            AnimationOptions {
                speedup: -1.0,
                ..Default::default()
            },
            "--speedup",
        ),
        (
            AnimationOptions {
                from: Some(2.0),
                ..Default::default()
            },
            "--from",
        ),
        (
            AnimationOptions {
                from: Some(0.5),
                to: Some(0.5),
                ..Default::default()
            },
            "--to",
        ),
        (
            AnimationOptions {
                max_frames: 1,
                ..Default::default()
            },
            "--max-frames",
        ),
    ];
    for (opts, flag) in cases {
        let e = animation(&run, &opts).unwrap_err().to_string();
        assert!(e.starts_with(flag), "{flag}: {e}");
    }
    let a = animation(
        &run,
        &AnimationOptions {
            from: Some(0.4),
            to: Some(0.8),
            fps: 100.0,
            speedup: 0.5,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(a.frames, 41);
    assert!((a.playback_s - 0.8).abs() < 1e-9);
    // Too many frames at the rate asked for: the highest rate that fits.
    let capped = animation(
        &run,
        &AnimationOptions {
            max_frames: 10,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(
        capped.frames <= 10 && capped.frames >= 8,
        "{}",
        capped.frames
    );
}
