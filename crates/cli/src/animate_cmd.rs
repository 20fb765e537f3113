//! `kangaroo animate DIR`: `DIR/animation.svg`, the leg of a `kangaroo simulate` output to
//! scale on its road, animated (SVG with SMIL, no script).

use crate::failure::Failure;
use anyhow::anyhow;
use clap::Args;
use kangaroo_report::{AnimationOptions, MAX_FRAMES, write_animation};
use std::path::PathBuf;
use std::time::Instant;

/// `kangaroo animate`.
#[derive(Debug, Args)]
pub struct AnimateArgs {
    /// A `kangaroo simulate` output directory (holding trajectory.csv and summary.json).
    pub dir: PathBuf,
    /// Frames per second of simulated time (each frame a recorded row, so the rate is rounded
    /// to a whole number of rows).
    #[arg(long, default_value_t = 30.0, allow_negative_numbers = true)]
    pub fps: f64,
    /// First instant shown [s] (default: the run's start).
    #[arg(long, allow_negative_numbers = true)]
    pub from: Option<f64>,
    /// Last instant shown [s] (default: the run's end).
    #[arg(long, allow_negative_numbers = true)]
    pub to: Option<f64>,
    /// Playback speed: simulated seconds per second shown (0.25: four times slower).
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub speedup: f64,
    /// Most frames the animation may have: a span with more at --fps is shown at the highest
    /// frame rate that fits.
    #[arg(long, default_value_t = MAX_FRAMES)]
    pub max_frames: usize,
}

/// Runs `kangaroo animate`.
pub fn run(a: &AnimateArgs) -> Result<(), Failure> {
    let start = Instant::now();
    let opts = AnimationOptions {
        fps: a.fps,
        from: a.from,
        to: a.to,
        speedup: a.speedup,
        max_frames: a.max_frames,
    };
    // The run's writer and this one, one at a time: a `simulate` writing DIR meanwhile would
    // mix two runs' files. And DIR must take the file before anything is read.
    let mut _lock = None;
    if a.dir.is_dir() {
        let svg = a.dir.join("animation.svg");
        if svg.exists() && !svg.is_file() {
            return Err(Failure::Input(anyhow!(
                "{}: not a regular file; remove it, `kangaroo animate` writes a file there",
                svg.display()
            )));
        }
        kangaroo_sim::check_writable(&a.dir).map_err(|e| {
            Failure::Input(anyhow!(
                "DIR {}: cannot write animation.svg there ({e}); make it writable",
                a.dir.display()
            ))
        })?;
        _lock = Some(
            kangaroo_sim::DirLock::acquire(&a.dir)
                .map_err(|e| Failure::Input(anyhow!("DIR {}: {e}", a.dir.display())))?,
        );
    }
    let (path, anim) = write_animation(&a.dir, &opts)?;
    println!(
        "wrote {} ({} frames, one per {} s of {:.3} s simulated, playing {:.3} s; {} kB{}) in {:.2} s",
        path.display(),
        anim.frames,
        kangaroo_sim::number(anim.step_s),
        anim.span_s,
        anim.playback_s,
        anim.svg.len().div_ceil(1000),
        if anim.contact_frames > 0 {
            format!("; a bump stop in contact in {} frames", anim.contact_frames)
        } else {
            String::new()
        },
        start.elapsed().as_secs_f64()
    );
    Ok(())
}
