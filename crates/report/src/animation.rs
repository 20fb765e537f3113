//! The animation of one run (`kangaroo animate DIR`, and the pothole run of `kangaroo
//! reproduce`'s report): `animation.svg`, a self-contained SVG animated with SMIL and no
//! script, of the leg to scale on the recorded road passing at the run's speed.
//!
//! The rods, joints, body and line ends are the postures of [`Frames`] (the model's kinematics
//! at recorded rows), moved linearly between frames; the road is the recorded `road_z_m`, the
//! height under the wheel at each instant, laid out ahead of the wheel at `v·t` so that it
//! slides past at the speed `v`. The tyre is a point contact in the model (no radius enters its
//! equations): the wheel is drawn with the radius [`WHEEL_RADIUS_M`] and the road
//! `δ₀ − WHEEL_RADIUS_M` below the wheel centre at rest, so that the circle's overlap with the
//! road is the tyre's compression `δ = δ₀ + z_road − Δz_wheel` (`kangaroo_mechanics::Tyre`).
//! Each line is drawn twice, side by side: its spring and damper coloured by their tension
//! (`<line>_force_n`), its muscle dashed and coloured by its pressure
//! (`<line>_pam_pressure_bar`). A bump stop in contact in the rows of a frame lights a ring at
//! its rod's proximal joint and its name in the legend. A cursor on the plot of body
//! acceleration moves on the same clock as every other animation.

use crate::animation_frames::{AnimatedRun, AnimationOptions, Frames};
use kangaroo_experiments::ExperimentError;
use kangaroo_sim::{LegFigure, Posture, write_atomic};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The radius the wheel is drawn with [m]: a drawing choice, the model's tyre being a point
/// contact (`docs/model.md`).
pub const WHEEL_RADIUS_M: f64 = 0.12;

/// Shortest playback of an animation [s]: one shorter would flash by unseen.
const MIN_PLAYBACK_S: f64 = 0.1;

/// The picture's size [px].
const SIZE: [f64; 2] = [960.0, 540.0];
/// The leg's scene: left, top, right, bottom [px].
const SCENE: [f64; 4] = [0.0, 46.0, 640.0, 540.0];
/// The acceleration plot's axes [px].
const PLOT: [f64; 4] = [700.0, 350.0, 940.0, 490.0];
/// The colour scale (viridis at five stops: dark blue low, yellow high).
const RAMP: [[u8; 3]; 5] = [
    [0x44, 0x01, 0x54],
    [0x3b, 0x52, 0x8b],
    [0x21, 0x91, 0x8c],
    [0x5e, 0xc9, 0x62],
    [0xfd, 0xe7, 0x25],
];

/// An animation, written.
#[derive(Debug, Clone)]
pub struct Animation {
    /// The SVG text.
    pub svg: String,
    /// Its frames.
    pub frames: usize,
    /// Simulated time between frames [s].
    pub step_s: f64,
    /// The simulated span shown [s].
    pub span_s: f64,
    /// How long one pass of it plays [s].
    pub playback_s: f64,
    /// Frames in whose rows a bump stop is in contact.
    pub contact_frames: usize,
}

/// Writes `dir/animation.svg` of the `kangaroo simulate` output in `dir`; returns its path.
pub fn write_animation(
    dir: &Path,
    opts: &AnimationOptions,
) -> Result<(PathBuf, Animation), ExperimentError> {
    let run = AnimatedRun::read(dir)?;
    let a = animation(&run, opts)?;
    let path = dir.join("animation.svg");
    write_svg(&path, &a)?;
    Ok((path, a))
}

/// Writes `a` to `path`, whole or not at all.
pub fn write_svg(path: &Path, a: &Animation) -> Result<(), ExperimentError> {
    write_atomic(path, |w| w.write_all(a.svg.as_bytes())).map_err(|source| ExperimentError::Io {
        path: path.display().to_string(),
        source,
    })
}

/// The animation of `run` under `opts`.
pub fn animation(run: &AnimatedRun, opts: &AnimationOptions) -> Result<Animation, ExperimentError> {
    let frames = Frames::of(run, opts)?;
    let delta0 = LegFigure::new(&run.model)?.static_tyre_deflection();
    let ch = &run.channels;
    let t = &ch["t_s"];
    let (first, last) = (frames.rows[0], frames.rows[frames.rows.len() - 1]);
    let span_s = t[last] - t[first];
    let playback_s = span_s / opts.speedup;
    if playback_s < MIN_PLAYBACK_S {
        return Err(ExperimentError::Input {
            flag: "--speedup".into(),
            value: opts.speedup.to_string(),
            allowed: format!(
                "a playback of at least {MIN_PLAYBACK_S} s: {} s of the run at this speed-up would play in {} s; lower --speedup or widen --from/--to",
                kangaroo_analysis::number(span_s),
                kangaroo_analysis::number(playback_s)
            ),
        });
    }
    let view = View::fit(&frames.postures, &ch["road_z_m"][first..=last], delta0);
    let mut svg = Svg {
        out: String::new(),
        // Full precision: a short playback rounded would be `0s`, which does not animate.
        dur: format!("{playback_s}s"),
    };
    let frame_ts: Vec<f64> = frames.rows.iter().map(|&r| t[r]).collect();
    svg.open(&run.title, &run.subtitle);
    svg.road(run, &view, &frames, delta0);
    svg.leg(ch, &view, &frames);
    svg.legend(run, ch, &frames, opts);
    svg.acc_plot(&ch["body_acc_mps2"][first..=last], &frame_ts);
    svg.out.push_str("</svg>\n");
    let contact_frames = (0..frames.rows.len().saturating_sub(1))
        .filter(|&k| frames.contact.iter().any(|c| c[k]))
        .count();
    Ok(Animation {
        svg: svg.out,
        frames: frames.rows.len(),
        step_s: frames.step_s,
        span_s,
        playback_s,
        contact_frames,
    })
}

/// World metres to picture pixels: `x_px = x0 + s x`, `y_px = y0 − s z`.
#[derive(Debug, Clone, Copy)]
struct View {
    s: f64,
    x0: f64,
    y0: f64,
}

impl View {
    /// The largest scale that shows every posture, the wheel and the road under it.
    fn fit(postures: &[Posture], road: &[f64], delta0: f64) -> Self {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        let mut grow = |p: [f64; 2]| {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        };
        for p in postures {
            p.rods.iter().flatten().for_each(|&q| grow(q));
            p.body.iter().for_each(|&q| grow(q));
            let [x, z] = p.wheel;
            grow([x - WHEEL_RADIUS_M, z - WHEEL_RADIUS_M]);
            grow([x + WHEEL_RADIUS_M, z + WHEEL_RADIUS_M]);
        }
        for &z in road {
            grow([0.0, z + delta0 - WHEEL_RADIUS_M]);
        }
        let margin = 40.0;
        let (w, h) = (
            SCENE[2] - SCENE[0] - 2.0 * margin,
            SCENE[3] - SCENE[1] - 2.0 * margin,
        );
        let s = (w / (hi[0] - lo[0])).min(h / (hi[1] - lo[1]));
        Self {
            s,
            x0: SCENE[0] + margin + 0.5 * (w - s * (hi[0] - lo[0])) - s * lo[0],
            y0: SCENE[1] + margin + 0.5 * (h - s * (hi[1] - lo[1])) + s * hi[1],
        }
    }

    fn px(&self, p: [f64; 2]) -> [f64; 2] {
        [self.x0 + self.s * p[0], self.y0 - self.s * p[1]]
    }
}

/// A number for the SVG, to `digits` decimals, without trailing zeros.
fn num(v: f64, digits: usize) -> String {
    let mut s = format!("{v:.digits$}");
    if s.contains('.') {
        while s.ends_with('0') {
            s.pop();
        }
        if s.ends_with('.') {
            s.pop();
        }
    }
    if s == "-0" { "0".into() } else { s }
}

/// The colour of `v` on the scale `[lo, hi]`.
fn colour(v: f64, lo: f64, hi: f64) -> String {
    let u = if hi > lo {
        ((v - lo) / (hi - lo)).clamp(0.0, 1.0)
    } else {
        0.5
    };
    let x = u * (RAMP.len() - 1) as f64;
    let i = (x.floor() as usize).min(RAMP.len() - 2);
    let f = x - i as f64;
    let c: Vec<u8> = (0..3)
        .map(|k| {
            (RAMP[i][k] as f64 + f * (RAMP[i + 1][k] as f64 - RAMP[i][k] as f64)).round() as u8
        })
        .collect();
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

/// The largest of a set of channels over every recorded row of the run (not only the frames
/// shown), so that one run's animations share their colour scale whatever their span.
fn largest(ch: &crate::run_plot::Channels, names: &[String]) -> f64 {
    names
        .iter()
        .flat_map(|n| ch[n].iter())
        .fold(0.0, |m: f64, &v| m.max(v))
}

/// The largest change of a set of force channels from their first row (the rest), over every
/// recorded row of the run, and at least 1 N (a leg at rest has a scale, its rounding no
/// colour).
fn largest_change(ch: &crate::run_plot::Channels, names: &[String]) -> f64 {
    names
        .iter()
        .flat_map(|n| ch[n].iter().map(move |v| (v - ch[n][0]).abs()))
        .fold(1.0, f64::max)
}

/// `s` cut to `n` characters, an ellipsis marking the cut.
fn clip(s: &str, n: usize) -> String {
    if s.chars().count() <= n {
        return s.to_string();
    }
    let mut out: String = s.chars().take(n - 1).collect();
    out.push('…');
    out
}

/// A point of a posture.
type Pick = fn(&Posture) -> [f64; 2];

/// The SVG being written, and the clock of all its animations.
struct Svg {
    out: String,
    dur: String,
}

/// The names of the three lines, in the leg's order.
const LINES: [&str; 3] = ["foot", "calf", "thigh"];

impl Svg {
    fn open(&mut self, title: &str, subtitle: &str) {
        let _ = write!(
            self.out,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" font-family=\"DejaVu Sans, Arial, sans-serif\" font-size=\"12\">\n\
             <title>kangaroo leg: {title}</title>\n\
             <rect width=\"{w}\" height=\"{h}\" fill=\"#ffffff\"/>\n\
             <defs><clipPath id=\"leg-scene\"><rect x=\"{sx}\" y=\"{sy}\" width=\"{sw}\" height=\"{sh}\"/></clipPath>{grad}</defs>\n\
             <text x=\"12\" y=\"22\" font-size=\"15\">Kangaroo leg, {shown}</text>\n\
             <text x=\"12\" y=\"38\" font-size=\"11\" fill=\"#555\">{sub}</text>\n",
            w = SIZE[0],
            h = SIZE[1],
            title = escape(title),
            shown = escape(&clip(title, 75)),
            sub = escape(&clip(subtitle, 130)),
            sx = SCENE[0],
            sy = SCENE[1],
            sw = SCENE[2] - SCENE[0],
            sh = SCENE[3] - SCENE[1],
            grad = gradient(),
        );
    }

    /// An element `<tag fixed …/>` with attributes `(name, values, discrete)`, each animated
    /// through its values (evenly spaced over the clock) where they change: linearly, or held
    /// from one to the next where `discrete`.
    fn element(&mut self, tag: &str, fixed: &str, attrs: &[(&str, Vec<String>, bool)]) {
        let mut attributes = String::new();
        let mut children = String::new();
        for (name, values, discrete) in attrs {
            let _ = write!(attributes, " {name}=\"{}\"", values[0]);
            if values.iter().any(|v| *v != values[0]) {
                let mode = if *discrete {
                    " calcMode=\"discrete\""
                } else {
                    ""
                };
                let _ = write!(
                    children,
                    "<animate attributeName=\"{name}\" dur=\"{}\" repeatCount=\"indefinite\"{mode} values=\"{}\"/>",
                    self.dur,
                    values.join(";")
                );
            }
        }
        if children.is_empty() {
            let _ = writeln!(self.out, "<{tag} {fixed}{attributes}/>");
        } else {
            let _ = writeln!(self.out, "<{tag} {fixed}{attributes}>{children}</{tag}>");
        }
    }

    /// The road: the recorded heights laid out at `v·t` ahead of the wheel, sliding past.
    fn road(&mut self, run: &AnimatedRun, view: &View, frames: &Frames, delta0: f64) {
        let ch = &run.channels;
        let (t, z) = (&ch["t_s"], &ch["road_z_m"]);
        let v = run.speed_mps;
        let t0 = t[frames.rows[0]];
        let t1 = t[frames.rows[frames.rows.len() - 1]];
        let (left, right) = (SCENE[0] - view.x0, SCENE[2] - view.x0);
        // World x of each row's road, from the wheel at the first frame [m].
        let visible = |i: usize| {
            let x = v * (t[i] - t0);
            x * view.s >= left - 2.0 && x * view.s <= right + v * (t1 - t0) * view.s + 2.0
        };
        let pts: Vec<[f64; 2]> = (0..t.len())
            .filter(|&i| visible(i))
            .map(|i| view.px([v * (t[i] - t0), z[i] + delta0 - WHEEL_RADIUS_M]))
            .collect();
        let pts = simplify(&pts, 0.25);
        let line: Vec<String> = pts
            .iter()
            .map(|p| format!("{},{}", num(p[0], 1), num(p[1], 1)))
            .collect();
        let (x_first, x_last) = (pts[0][0], pts[pts.len() - 1][0]);
        let ground = format!(
            "{} {},{} {},{}",
            line.join(" "),
            num(x_last, 1),
            SCENE[3],
            num(x_first, 1),
            SCENE[3]
        );
        let slides: Vec<String> = frames
            .postures
            .iter()
            .zip(&frames.rows)
            .map(|(p, &r)| {
                let dx = view.s * (p.wheel[0] - v * (t[r] - t0));
                format!("{} 0", num(dx, 1))
            })
            .collect();
        let values = if frames.postures.iter().all(|p| p.wheel[0] == 0.0) {
            format!("0 0;{}", slides[slides.len() - 1])
        } else {
            slides.join(";")
        };
        let _ = writeln!(
            self.out,
            "<g clip-path=\"url(#leg-scene)\"><g><animateTransform attributeName=\"transform\" type=\"translate\" dur=\"{}\" repeatCount=\"indefinite\" values=\"{values}\"/>\n\
             <polygon points=\"{ground}\" fill=\"#e3d5b8\"/>\n<polyline points=\"{}\" fill=\"none\" stroke=\"#7a5a2e\" stroke-width=\"2\"/></g>",
            self.dur,
            line.join(" ")
        );
    }

    /// The wheel, rods, body, lines, muscles and stop rings.
    fn leg(&mut self, ch: &crate::run_plot::Channels, view: &View, frames: &Frames) {
        let ps = &frames.postures;
        let xy = |f: &dyn Fn(&Posture) -> [f64; 2]| -> (Vec<String>, Vec<String>) {
            ps.iter()
                .map(|p| {
                    let q = view.px(f(p));
                    (num(q[0], 1), num(q[1], 1))
                })
                .unzip()
        };
        let r = num(WHEEL_RADIUS_M * view.s, 1);
        let (cx, cy) = xy(&|p| p.wheel);
        self.element(
            "circle",
            &format!(
                "r=\"{r}\" fill=\"#f4f4f4\" fill-opacity=\"0.6\" stroke=\"#222\" stroke-width=\"7\""
            ),
            &[("cx", cx, false), ("cy", cy, false)],
        );
        let segment = |svg: &mut Self,
                       fixed: &str,
                       ends: &dyn Fn(&Posture) -> [[f64; 2]; 2],
                       extra: Vec<(&str, Vec<String>, bool)>| {
            let (x1, y1) = xy(&|p| ends(p)[0]);
            let (x2, y2) = xy(&|p| ends(p)[1]);
            let mut attrs = vec![
                ("x1", x1, false),
                ("y1", y1, false),
                ("x2", x2, false),
                ("y2", y2, false),
            ];
            attrs.extend(extra);
            svg.element("line", fixed, &attrs);
        };
        // The body (rod 4) under everything else, then rods 1–3.
        segment(
            self,
            "stroke=\"#4a6fa5\" stroke-width=\"18\" stroke-linecap=\"round\"",
            &|p| p.body,
            Vec::new(),
        );
        for k in 0..3 {
            segment(
                self,
                "stroke=\"#333\" stroke-width=\"7\" stroke-linecap=\"round\"",
                &|p| p.rods[k],
                Vec::new(),
            );
        }
        // Spring-damper and muscle of each line, side by side.
        let intervals = frames.rows.len() - 1;
        let names = |suffix: &str| -> Vec<String> {
            LINES.iter().map(|l| format!("{l}{suffix}")).collect()
        };
        let df = largest_change(ch, &names("_force_n"));
        let phi = largest(ch, &names("_pam_pressure_bar"));
        for (k, line) in LINES.iter().enumerate().take(ps[0].lines.len()) {
            let colours = |name: String, rest: f64, lo: f64, hi: f64| -> Vec<String> {
                frames.rows[..intervals]
                    .iter()
                    .map(|&i| colour(ch[&name][i] - rest, lo, hi))
                    .collect()
            };
            let force = format!("{line}_force_n");
            let spring = colours(force.clone(), ch[&force][0], -df, df);
            segment(
                self,
                "stroke-width=\"3.5\" stroke-linecap=\"round\"",
                &|p| offset(p.lines[k], view, 3.0),
                vec![("stroke", spring, true)],
            );
            let muscle = if phi > 0.0 {
                colours(format!("{line}_pam_pressure_bar"), 0.0, 0.0, phi)
            } else {
                vec!["#9a9a9a".to_string()]
            };
            segment(
                self,
                "stroke-width=\"3.5\" stroke-dasharray=\"6 3\"",
                &|p| offset(p.lines[k], view, -3.0),
                vec![("stroke", muscle, true)],
            );
        }
        // Joints: o, a, c, d.
        let joints: [Pick; 4] = [|p| p.wheel, |p| p.ankle, |p| p.rods[1][1], |p| p.rods[2][1]];
        for j in joints {
            let (cx, cy) = xy(&j);
            self.element(
                "circle",
                "r=\"4.5\" fill=\"#fff\" stroke=\"#111\" stroke-width=\"2\"",
                &[("cx", cx, false), ("cy", cy, false)],
            );
        }
        let (cx, cy) = xy(&|p| p.body_centroid);
        self.element(
            "circle",
            "r=\"4\" fill=\"#fff\"",
            &[("cx", cx, false), ("cy", cy, false)],
        );
        // Stop rings at each limited rod's proximal joint, lit in the frames with a contact.
        for (s, contact) in frames.contact.iter().enumerate() {
            let rod = ps[0].stops[s].rod;
            let (cx, cy) = xy(&|p| p.rods[rod][0]);
            let lit: Vec<String> = contact
                .iter()
                .map(|&c| if c { "1" } else { "0" }.to_string())
                .collect();
            self.element(
                "circle",
                "r=\"13\" fill=\"none\" stroke=\"#e8261c\" stroke-width=\"4\"",
                &[("cx", cx, false), ("cy", cy, false), ("opacity", lit, true)],
            );
        }
        // A scale bar of 0.1 m.
        let y = SCENE[3] - 14.0;
        let _ = writeln!(
            self.out,
            "<line x1=\"14\" y1=\"{y}\" x2=\"{}\" y2=\"{y}\" stroke=\"#000\" stroke-width=\"2\"/><text x=\"14\" y=\"{}\">0.1 m</text></g>",
            num(14.0 + 0.1 * view.s, 1),
            y - 5.0
        );
    }

    /// The colour scales, the stops' lights and what is drawn how.
    fn legend(
        &mut self,
        run: &AnimatedRun,
        ch: &crate::run_plot::Channels,
        frames: &Frames,
        opts: &AnimationOptions,
    ) {
        let names = |suffix: &str| -> Vec<String> {
            LINES.iter().map(|l| format!("{l}{suffix}")).collect()
        };
        let df = largest_change(ch, &names("_force_n"));
        let phi = largest(ch, &names("_pam_pressure_bar"));
        let x = PLOT[0] - 40.0;
        let mut y = 60.0;
        let text = |out: &mut String, y: f64, s: &str| {
            let _ = writeln!(out, "<text x=\"{x}\" y=\"{y}\">{}</text>", escape(s));
        };
        text(
            &mut self.out,
            y,
            "springs (solid): tension change from rest [N]",
        );
        y += 8.0;
        let bar = |out: &mut String, y: f64, lo: String, hi: String| {
            let _ = writeln!(
                out,
                "<rect x=\"{x}\" y=\"{y}\" width=\"200\" height=\"10\" fill=\"url(#leg-ramp)\"/><text x=\"{x}\" y=\"{}\" font-size=\"10\">{lo}</text><text x=\"{}\" y=\"{}\" font-size=\"10\" text-anchor=\"end\">{hi}</text>",
                y + 22.0,
                x + 200.0,
                y + 22.0
            );
        };
        bar(
            &mut self.out,
            y,
            format!("−{} (slacker)", num(df, 0)),
            format!("+{} (tighter)", num(df, 0)),
        );
        y += 46.0;
        if phi > 0.0 {
            text(&mut self.out, y, "muscles (dashed): gauge pressure [bar]");
            y += 8.0;
            bar(&mut self.out, y, "0".into(), num(phi, 2));
            y += 46.0;
        } else {
            text(
                &mut self.out,
                y,
                "muscles (dashed): no pressure in this run",
            );
            y += 30.0;
        }
        text(&mut self.out, y, "bump stops (red ring: in contact)");
        y += 8.0;
        for (s, name) in frames.stop_names.iter().enumerate() {
            let bx = x + 68.0 * s as f64;
            let lit: Vec<String> = frames.contact[s]
                .iter()
                .map(|&c| if c { "#e8261c" } else { "#eeeeee" }.to_string())
                .collect();
            self.element(
                "rect",
                &format!("x=\"{bx}\" y=\"{y}\" width=\"60\" height=\"18\" stroke=\"#999\""),
                &[("fill", lit, true)],
            );
            let label = name.replace("theta", "θ");
            let _ = writeln!(
                self.out,
                "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{label}</text>",
                bx + 30.0,
                y + 13.0
            );
        }
        y += 44.0;
        let note = [
            format!("wheel drawn r = {WHEEL_RADIUS_M} m (a point-contact tyre)"),
            format!("road at {} km/h, to scale", num(run.speed_mps * 3.6, 2)),
            format!(
                "{} frames, one per {} s; playback ×{}",
                frames.rows.len(),
                num(frames.step_s, 4),
                num(opts.speedup, 3)
            ),
        ];
        for n in note {
            text(&mut self.out, y, &n);
            y += 17.0;
        }
    }

    /// The body acceleration over the shown span, with the time cursor.
    fn acc_plot(&mut self, acc: &[f64], frame_ts: &[f64]) {
        let [x0, y0, x1, y1] = PLOT;
        let (least, most) = acc
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |r, &a| {
                (r.0.min(a), r.1.max(a))
            });
        let (lo, hi) = (least.min(0.0), most.max(0.0));
        let pad = 0.05 * (hi - lo).max(1e-9);
        let (lo, hi) = (lo - pad, hi + pad);
        let y = |a: f64| y1 - (a - lo) / (hi - lo) * (y1 - y0);
        // At most two points (the least and the largest) per pixel column.
        let cols = (x1 - x0) as usize;
        let mut pts = Vec::new();
        let n = acc.len();
        for c in 0..cols {
            let (a, b) = (
                c * n / cols,
                ((c + 1) * n / cols).max(c * n / cols + 1).min(n),
            );
            if a >= n {
                break;
            }
            let part = &acc[a..b];
            let (mn, mx) = part
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |r, &v| {
                    (r.0.min(v), r.1.max(v))
                });
            let px = x0 + c as f64;
            pts.push(format!("{},{}", num(px, 1), num(y(mn), 1)));
            if mx != mn {
                pts.push(format!("{},{}", num(px, 1), num(y(mx), 1)));
            }
        }
        let (t0, t1) = (frame_ts[0], frame_ts[frame_ts.len() - 1]);
        let _ = writeln!(
            self.out,
            "<text x=\"{x0}\" y=\"{}\">body acceleration [m/s²]</text>\n\
             <rect x=\"{x0}\" y=\"{y0}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#888\"/>\n\
             <line x1=\"{x0}\" y1=\"{z}\" x2=\"{x1}\" y2=\"{z}\" stroke=\"#ccc\"/>\n\
             <polyline points=\"{}\" fill=\"none\" stroke=\"#1f4e9c\" stroke-width=\"1.2\"/>\n\
             <text x=\"{}\" y=\"{}\" font-size=\"10\" text-anchor=\"end\">max {}</text><text x=\"{}\" y=\"{}\" font-size=\"10\" text-anchor=\"end\">min {}</text>\n\
             <text x=\"{x0}\" y=\"{}\" font-size=\"10\">{} s</text><text x=\"{x1}\" y=\"{}\" font-size=\"10\" text-anchor=\"end\">{} s</text><text x=\"{}\" y=\"{}\" font-size=\"10\" text-anchor=\"middle\">time</text>",
            y0 - 8.0,
            x1 - x0,
            y1 - y0,
            pts.join(" "),
            x0 - 4.0,
            y(most) + 4.0,
            num(most, 2),
            x0 - 4.0,
            y(least) + 4.0,
            num(least, 2),
            y1 + 14.0,
            num(t0, 3),
            y1 + 14.0,
            num(t1, 3),
            0.5 * (x0 + x1),
            y1 + 14.0,
            z = num(y(0.0), 1),
        );
        let _ = writeln!(
            self.out,
            "<line x1=\"{x0}\" y1=\"{}\" x2=\"{x0}\" y2=\"{}\" stroke=\"#e8261c\" stroke-width=\"2\"><animate attributeName=\"x1\" dur=\"{d}\" repeatCount=\"indefinite\" values=\"{x0};{x1}\"/><animate attributeName=\"x2\" dur=\"{d}\" repeatCount=\"indefinite\" values=\"{x0};{x1}\"/></line>",
            y0 - 2.0,
            y1 + 2.0,
            d = self.dur
        );
    }
}

/// The segment `ends` moved sideways by `by` pixels in the picture.
fn offset(ends: [[f64; 2]; 2], view: &View, by: f64) -> [[f64; 2]; 2] {
    let (dx, dz) = (ends[1][0] - ends[0][0], ends[1][1] - ends[0][1]);
    let len = dx.hypot(dz).max(1e-12);
    let (nx, nz) = (-dz / len * by / view.s, dx / len * by / view.s);
    [
        [ends[0][0] + nx, ends[0][1] + nz],
        [ends[1][0] + nx, ends[1][1] + nz],
    ]
}

/// Most points [`simplify`] leaves out in a row, which bounds its work on a long straight road.
const MAX_SKIPPED: usize = 256;

/// The points of a polyline needed to draw it within `tol` pixels: a point is left out while
/// every point left out since the last one kept lies within `tol` of the chord from that one to
/// the next, and fewer than [`MAX_SKIPPED`] are (the ends are always kept).
fn simplify(pts: &[[f64; 2]], tol: f64) -> Vec<[f64; 2]> {
    if pts.len() < 3 {
        return pts.to_vec();
    }
    let mut out = vec![pts[0]];
    let mut kept = 0;
    for i in 1..pts.len() - 1 {
        let (a, b) = (pts[kept], pts[i + 1]);
        let off = |p: [f64; 2]| {
            let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
            let len = dx.hypot(dy);
            if len == 0.0 {
                (p[0] - a[0]).hypot(p[1] - a[1])
            } else {
                ((p[0] - a[0]) * dy - (p[1] - a[1]) * dx).abs() / len
            }
        };
        if i - kept >= MAX_SKIPPED || pts[kept + 1..=i].iter().any(|&p| off(p) > tol) {
            out.push(pts[i]);
            kept = i;
        }
    }
    out.push(pts[pts.len() - 1]);
    out
}

/// The `<linearGradient>` of the colour scale.
fn gradient() -> String {
    let stops: String = (0..RAMP.len())
        .map(|i| {
            let u = i as f64 / (RAMP.len() - 1) as f64;
            format!(
                "<stop offset=\"{u}\" stop-color=\"{}\"/>",
                colour(u, 0.0, 1.0)
            )
        })
        .collect();
    format!("<linearGradient id=\"leg-ramp\">{stops}</linearGradient>")
}

/// Text for XML.
fn escape(s: &str) -> String {
    // XML 1.0 forbids the control characters but tab, newline and carriage return.
    s.chars()
        .map(|c| {
            if c.is_control() && !matches!(c, '\t' | '\n' | '\r') {
                '\u{fffd}'
            } else {
                c
            }
        })
        .collect::<String>()
        .replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}
