//! `kangaroo animate`'s SVG in a headless Chromium: screenshots at three instants of a pothole
//! run show the leg in three postures, and the browser reports no error on the page.
//!
//! The browser is `chromium` (or `chromium-browser`, `google-chrome`) on the `PATH`, or the one
//! `KANGAROO_CHROMIUM` names. Without one the test says why and passes, unless
//! `KANGAROO_REQUIRE_BROWSER=1`, which makes a missing browser a failure.
//!
//! Where the clock stands when a headless browser takes its screenshot is not repeatable (its
//! virtual time runs on from the page's load by an amount that varies), so each screenshot is
//! of a copy of the SVG whose every animation is slowed a thousandfold and begun that far into
//! its clock, `begin="-1000 t"`: the browser shows the SMIL animation itself at `t`, give or
//! take a thousandth of the time it takes. The instants are 0.1 s (at rest before the
//! pothole), 0.6 s (in it, a stop in contact) and 0.9 s (the rebound) of the run.
//! `KANGAROO_KEEP_SCREENSHOTS=DIR` copies the three screenshots to `DIR` for a look.

mod common;
use common::{kangaroo, scratch, stderr};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The browser to run, if there is one.
fn browser() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("KANGAROO_CHROMIUM") {
        return Some(PathBuf::from(p));
    }
    let path = std::env::var_os("PATH")?;
    ["chromium", "chromium-browser", "google-chrome"]
        .iter()
        .flat_map(|name| std::env::split_paths(&path).map(move |d| d.join(name)))
        .find(|p| p.is_file())
}

/// A screenshot of `page` after `budget_ms` of virtual time, and the browser's log.
fn screenshot(chromium: &Path, page: &Path, budget_ms: u32, dir: &Path) -> (PathBuf, String) {
    let png = dir.join(format!(
        "shot-{}.png",
        page.file_stem().unwrap().to_string_lossy()
    ));
    let o = Command::new(chromium)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--hide-scrollbars",
            "--enable-logging=stderr",
            "--v=0",
            "--window-size=960,540",
        ])
        .arg(format!("--user-data-dir={}", dir.join("profile").display()))
        .arg(format!("--virtual-time-budget={budget_ms}"))
        .arg(format!("--screenshot={}", png.display()))
        .arg(format!("file://{}", page.display()))
        .output()
        .expect("the browser runs");
    let log = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(o.status.success() && png.is_file(), "{log}");
    (png, log)
}

/// A copy of `svg` whose animations, slowed a thousandfold, stand at `t` [s of their clock].
fn frozen_at(svg: &str, t: f64) -> String {
    let mut out = String::with_capacity(svg.len());
    let mut rest = svg;
    while let Some(i) = rest.find("dur=\"") {
        let (head, tail) = rest.split_at(i + 5);
        let end = tail.find('"').expect("a closed attribute");
        let dur: f64 = tail[..end].trim_end_matches('s').parse().expect("seconds");
        out.push_str(head);
        out.push_str(&format!("{}s\" begin=\"-{}s", dur * 1000.0, t * 1000.0));
        rest = &tail[end..];
    }
    out.push_str(rest);
    out
}

/// The RGB pixels of a PNG and its width.
fn pixels(png: &Path) -> (Vec<u8>, usize) {
    let decoder = png::Decoder::new(std::fs::File::open(png).unwrap());
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    let channels = info.color_type.samples();
    let rgb = buf[..info.buffer_size()]
        .chunks(channels)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect();
    (rgb, info.width as usize)
}

/// Pixels that differ between two screenshots inside the leg's part of the scene (above the
/// road, left of the legend).
fn leg_pixels_differing(a: &(Vec<u8>, usize), b: &(Vec<u8>, usize)) -> usize {
    let w = a.1;
    let mut n = 0;
    for y in 40..400 {
        for x in 100..640 {
            let i = 3 * (y * w + x);
            if (0..3).any(|k| a.0[i + k].abs_diff(b.0[i + k]) > 40) {
                n += 1;
            }
        }
    }
    n
}

/// Console messages in a browser log (an SVG error is one: `"Error: <circle> attribute …"`).
fn console_lines(log: &str) -> Vec<&str> {
    log.lines().filter(|l| l.contains(":CONSOLE")).collect()
}

#[test]
fn three_instants_show_three_postures_and_no_console_error() {
    let Some(chromium) = browser() else {
        let why = "no chromium on the PATH (apt-get install chromium, or set KANGAROO_CHROMIUM)";
        assert!(
            std::env::var("KANGAROO_REQUIRE_BROWSER").as_deref() != Ok("1"),
            "KANGAROO_REQUIRE_BROWSER=1 and {why}"
        );
        eprintln!("skipped: {why}");
        return;
    };
    let dir = scratch("browser");
    let o = kangaroo(&[
        "simulate",
        "--road",
        "pothole",
        "--duration",
        "2",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = kangaroo(&["animate", dir.to_str().unwrap(), "--speedup", "0.25"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let svg = std::fs::read_to_string(dir.join("animation.svg")).unwrap();
    // Played four times slower: the clock's 0.4, 2.4 and 3.6 s are 0.1, 0.6 and 0.9 s of the run.
    let shots: Vec<(PathBuf, String)> = [0.4, 2.4, 3.6]
        .iter()
        .map(|&t| {
            let page = dir.join(format!("at-{t}.svg"));
            std::fs::write(&page, frozen_at(&svg, t)).unwrap();
            screenshot(&chromium, &page, 50, &dir)
        })
        .collect();
    for (png, log) in &shots {
        assert!(console_lines(log).is_empty(), "{}: {log}", png.display());
    }
    let px: Vec<_> = shots.iter().map(|(p, _)| pixels(p)).collect();
    for (i, j) in [(0, 1), (1, 2), (0, 2)] {
        let n = leg_pixels_differing(&px[i], &px[j]);
        assert!(
            n > 300,
            "screenshots {i} and {j} differ in only {n} pixels of the leg"
        );
    }
    // The check sees an error when there is one.
    let bad = dir.join("bad.svg");
    std::fs::write(
        &bad,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10\" height=\"10\"><circle cx=\"x\" r=\"1\"/></svg>",
    )
    .unwrap();
    let (_, log) = screenshot(&chromium, &bad, 100, &dir);
    assert_eq!(console_lines(&log).len(), 1, "{log}");
    if let Some(keep) = std::env::var_os("KANGAROO_KEEP_SCREENSHOTS") {
        let keep = PathBuf::from(keep);
        std::fs::create_dir_all(&keep).unwrap();
        for (p, _) in &shots {
            std::fs::copy(p, keep.join(p.file_name().unwrap())).unwrap();
        }
    }
    std::fs::remove_dir_all(&dir).ok();
}
