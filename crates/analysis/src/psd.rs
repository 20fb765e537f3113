//! Power spectral density estimates.
//!
//! [`welch`] is Welch's method of averaged modified periodograms (P. D. Welch, IEEE Trans. Audio
//! Electroacoust. 15(2), 1967): the signal is cut into overlapping segments, each is multiplied by
//! a window and transformed, and the squared magnitudes are averaged. The result is one-sided and
//! density scaled, so that `∫ PSD df` over `[0, fs/2]` equals the mean square of the signal
//! (its variance when the mean is zero). No detrending is done: subtract the mean first when the
//! variance is wanted.

use realfft::RealFftPlanner;
use thiserror::Error;

/// The taper applied to each segment before its transform.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Window {
    /// Periodic Hann window `w[j] = 0.5 (1 − cos(2π j / N))`, the usual choice for Welch.
    #[default]
    Hann,
    /// No taper (`w[j] = 1`): Bartlett's method when the overlap is zero.
    Rectangular,
}

impl Window {
    /// The window's `n` coefficients.
    pub fn coefficients(self, n: usize) -> Vec<f64> {
        match self {
            Window::Hann => (0..n)
                .map(|j| 0.5 * (1.0 - (std::f64::consts::TAU * j as f64 / n as f64).cos()))
                .collect(),
            Window::Rectangular => vec![1.0; n],
        }
    }
}

/// Why a spectrum could not be estimated.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PsdError {
    /// The sampling rate is not a positive finite number.
    #[error("sampling rate must be positive and finite, got {fs} Hz")]
    BadSampleRate {
        /// The rejected sampling rate [Hz].
        fs: f64,
    },
    /// The segment length is too small to transform.
    #[error("segment length must be at least 2 samples, got {segment_len}")]
    SegmentTooShort {
        /// The rejected segment length [samples].
        segment_len: usize,
    },
    /// The overlap is not smaller than the segment.
    #[error("overlap ({overlap}) must be smaller than the segment length ({segment_len})")]
    OverlapTooLarge {
        /// The rejected overlap [samples].
        overlap: usize,
        /// The segment length [samples].
        segment_len: usize,
    },
    /// The signal is shorter than one segment.
    #[error("signal has {len} samples, fewer than one segment of {segment_len}")]
    SignalTooShort {
        /// Signal length [samples].
        len: usize,
        /// Segment length [samples].
        segment_len: usize,
    },
    /// The signal holds a NaN or an infinity.
    #[error("signal sample {index} is not finite")]
    NonFinite {
        /// Index of the first non-finite sample.
        index: usize,
    },
}

/// A one-sided power spectral density.
#[derive(Debug, Clone, PartialEq)]
pub struct Psd {
    /// Bin frequencies `k fs / N` for `k = 0 … N/2` [Hz, or cycles per unit of the sample axis].
    pub frequencies: Vec<f64>,
    /// Density at each bin [signal unit² / Hz].
    pub density: Vec<f64>,
    /// Bin width `fs / N` [Hz].
    pub resolution: f64,
    /// Number of segments averaged.
    pub segments: usize,
}

impl Psd {
    /// `∫ PSD df` over the bins whose frequency lies in `[f_lo, f_hi)` (rectangle rule), i.e.
    /// the mean-square power of the signal in that band [signal unit²].
    pub fn band_power(&self, f_lo: f64, f_hi: f64) -> f64 {
        self.frequencies
            .iter()
            .zip(&self.density)
            .filter(|(f, _)| **f >= f_lo && **f < f_hi)
            .map(|(_, p)| p * self.resolution)
            .sum()
    }

    /// `∫ PSD df` over all bins: the mean square of the signal [signal unit²].
    pub fn total_power(&self) -> f64 {
        self.density.iter().sum::<f64>() * self.resolution
    }
}

/// Welch's averaged, windowed, one-sided periodogram of `signal` sampled at `fs`.
///
/// Segments of `segment_len` samples start every `segment_len − overlap` samples; trailing
/// samples that do not fill a segment are ignored. Each bin is
/// `P[k] = c · mean_s |X_s[k]|² / (fs Σ w²)` with `c = 2` except at DC and (even `N`) Nyquist,
/// where `c = 1`, so that `Σ P[k] · fs/N` equals the windowed mean square.
pub fn welch(
    signal: &[f64],
    fs: f64,
    segment_len: usize,
    overlap: usize,
    window: Window,
) -> Result<Psd, PsdError> {
    if !(fs.is_finite() && fs > 0.0) {
        return Err(PsdError::BadSampleRate { fs });
    }
    if segment_len < 2 {
        return Err(PsdError::SegmentTooShort { segment_len });
    }
    if overlap >= segment_len {
        return Err(PsdError::OverlapTooLarge {
            overlap,
            segment_len,
        });
    }
    if signal.len() < segment_len {
        return Err(PsdError::SignalTooShort {
            len: signal.len(),
            segment_len,
        });
    }
    if let Some(index) = signal.iter().position(|x| !x.is_finite()) {
        return Err(PsdError::NonFinite { index });
    }
    let w = window.coefficients(segment_len);
    let w_power: f64 = w.iter().map(|x| x * x).sum();
    let fft = RealFftPlanner::<f64>::new().plan_fft_forward(segment_len);
    let mut input = fft.make_input_vec();
    let mut output = fft.make_output_vec();
    let mut scratch = fft.make_scratch_vec();
    let mut acc = vec![0.0; output.len()];
    let step = segment_len - overlap;
    let mut segments = 0;
    let mut start = 0;
    while start + segment_len <= signal.len() {
        for (dst, (x, wj)) in input
            .iter_mut()
            .zip(signal[start..start + segment_len].iter().zip(&w))
        {
            *dst = x * wj;
        }
        fft.process_with_scratch(&mut input, &mut output, &mut scratch)
            .expect("buffers are made by the plan");
        for (a, c) in acc.iter_mut().zip(&output) {
            *a += c.norm_sqr();
        }
        segments += 1;
        start += step;
    }
    let scale = 1.0 / (fs * w_power * segments as f64);
    let last = acc.len() - 1;
    let density = acc
        .iter()
        .enumerate()
        .map(|(k, a)| {
            let one_sided = if k == 0 || (k == last && segment_len.is_multiple_of(2)) {
                1.0
            } else {
                2.0
            };
            one_sided * a * scale
        })
        .collect();
    let resolution = fs / segment_len as f64;
    Ok(Psd {
        frequencies: (0..acc.len()).map(|k| k as f64 * resolution).collect(),
        density,
        resolution,
        segments,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn variance(x: &[f64]) -> f64 {
        let m = x.iter().sum::<f64>() / x.len() as f64;
        x.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / x.len() as f64
    }

    #[test]
    fn sine_power_is_half_amplitude_squared_at_its_frequency() {
        let fs = 100.0;
        let (a, f) = (2.0, 12.5);
        let x: Vec<f64> = (0..10_000)
            .map(|j| a * (std::f64::consts::TAU * f * j as f64 / fs).sin())
            .collect();
        let psd = welch(&x, fs, 1024, 512, Window::Hann).unwrap();
        let expected = a * a / 2.0;
        assert!((psd.total_power() - expected).abs() < 1e-3 * expected);
        assert!((psd.band_power(12.0, 13.0) - expected).abs() < 1e-3 * expected);
        let peak = psd
            .density
            .iter()
            .enumerate()
            .max_by(|x, y| x.1.total_cmp(y.1))
            .unwrap()
            .0;
        assert!((psd.frequencies[peak] - f).abs() <= psd.resolution);
    }

    #[test]
    fn white_noise_is_flat_and_integrates_to_its_variance() {
        // A small linear congruential generator keeps the test free of extra dependencies.
        let mut state: u64 = 12345;
        let mut uniform = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let x: Vec<f64> = (0..200_000).map(|_| uniform()).collect();
        let fs = 50.0;
        let psd = welch(&x, fs, 256, 128, Window::Hann).unwrap();
        let var = variance(&x);
        assert!((psd.total_power() - var).abs() < 0.02 * var);
        let flat = 2.0 * var / fs;
        let mid = &psd.density[5..120];
        let mean = mid.iter().sum::<f64>() / mid.len() as f64;
        assert!((mean - flat).abs() < 0.02 * flat);
    }

    #[test]
    fn rectangular_window_parseval_is_exact_for_one_segment() {
        let x: Vec<f64> = (0..64).map(|j| ((j * 7 % 13) as f64) - 6.0).collect();
        let psd = welch(&x, 1.0, 64, 0, Window::Rectangular).unwrap();
        let ms = x.iter().map(|v| v * v).sum::<f64>() / 64.0;
        assert!((psd.total_power() - ms).abs() < 1e-12 * ms);
    }

    #[test]
    fn bad_arguments_are_errors() {
        let x = vec![0.0; 10];
        assert!(matches!(
            welch(&x, 0.0, 4, 0, Window::Hann),
            Err(PsdError::BadSampleRate { .. })
        ));
        assert!(matches!(
            welch(&x, 1.0, 1, 0, Window::Hann),
            Err(PsdError::SegmentTooShort { .. })
        ));
        assert!(matches!(
            welch(&x, 1.0, 4, 4, Window::Hann),
            Err(PsdError::OverlapTooLarge { .. })
        ));
        assert!(matches!(
            welch(&x, 1.0, 16, 0, Window::Hann),
            Err(PsdError::SignalTooShort { .. })
        ));
        let mut y = x.clone();
        y[3] = f64::NAN;
        assert_eq!(
            welch(&y, 1.0, 4, 0, Window::Hann),
            Err(PsdError::NonFinite { index: 3 })
        );
    }
}
