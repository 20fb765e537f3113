//! Splitting a spec into checked `key=value` pairs, and the random road's part of the grammar.

use std::fmt;

use crate::keys::{KINDS, KeyDoc, closest, grammar_help};
use crate::{Band, Iso8608, IsoClass, IsoMethod, RoadError, RoadPsd, Spacing, SweepLaw};

/// The pairs of one spec, checked against its kind's keys; each is taken at most once.
pub(crate) struct Pairs {
    kind: &'static str,
    keys: &'static [KeyDoc],
    values: Vec<(&'static str, String)>,
}

impl Pairs {
    /// Splits `spec` into its kind and pairs, rejecting unknown kinds and keys and repeats.
    pub(crate) fn new(spec: &str) -> Result<Self, RoadError> {
        let malformed = |reason: String| RoadError::Malformed {
            spec: spec.to_string(),
            reason,
            help: grammar_help(),
        };
        let trimmed = spec.trim();
        if trimmed.is_empty() {
            return Err(malformed("the spec is empty".into()));
        }
        let (kind_raw, rest) = trimmed.split_once(':').unwrap_or((trimmed, ""));
        let kind_given = kind_raw.trim().to_ascii_lowercase();
        let Some(&(kind, _, keys)) = KINDS.iter().find(|(k, _, _)| *k == kind_given) else {
            return Err(RoadError::UnknownKind {
                suggestion: closest(&kind_given, KINDS.iter().map(|(k, _, _)| *k)),
                kind: kind_given,
                help: grammar_help(),
            });
        };
        let mut values: Vec<(&'static str, String)> = Vec::new();
        for piece in rest.split(',').map(str::trim).filter(|p| !p.is_empty()) {
            let Some((k, v)) = piece.split_once('=') else {
                return Err(malformed(format!("`{piece}` is not key=value")));
            };
            let k = k.trim().to_ascii_lowercase();
            // A seed on a road that is not random is taken and ignored, so that one loop over
            // seeds can drive every kind ([`crate::RoadSpec::ignored_seed`] says so).
            if k == "seed" && keys.iter().all(|d| d.name != "seed") {
                continue;
            }
            let Some(doc) = keys.iter().find(|d| d.name == k) else {
                return Err(RoadError::UnknownKey {
                    kind: kind.to_string(),
                    suggestion: closest(&k, keys.iter().map(|d| d.name)),
                    key: k,
                    valid: if keys.is_empty() {
                        "none".to_string()
                    } else {
                        keys.iter().map(|d| d.name).collect::<Vec<_>>().join(", ")
                    },
                });
            };
            if values.iter().any(|(n, _)| *n == doc.name) {
                return Err(RoadError::DuplicateKey {
                    kind: kind.to_string(),
                    key: k,
                });
            }
            values.push((doc.name, v.trim().to_string()));
        }
        Ok(Pairs { kind, keys, values })
    }

    /// The kind's name.
    pub(crate) fn kind(&self) -> &'static str {
        self.kind
    }

    fn doc(&self, key: &str) -> (&'static str, &'static str) {
        self.keys
            .iter()
            .find(|d| d.name == key)
            .map_or(("", "-"), |d| (d.doc, d.unit))
    }

    /// The raw value of `key`, if given.
    pub(crate) fn string(&mut self, key: &str) -> Result<Option<String>, RoadError> {
        let Some(i) = self.values.iter().position(|(n, _)| *n == key) else {
            return Ok(None);
        };
        let (_, v) = self.values.remove(i);
        if v.is_empty() {
            let (doc, unit) = self.doc(key);
            return Err(RoadError::bad_value(key, "", doc, unit));
        }
        Ok(Some(v))
    }

    /// The value of `key` parsed by `from`, if given; a parse failure names the key and unit.
    pub(crate) fn choice<T>(
        &mut self,
        key: &str,
        from: impl Fn(&str) -> Option<T>,
    ) -> Result<Option<T>, RoadError> {
        match self.string(key)? {
            None => Ok(None),
            Some(v) => match from(&v.to_ascii_lowercase()) {
                Some(t) => Ok(Some(t)),
                None => {
                    let (doc, unit) = self.doc(key);
                    Err(RoadError::bad_value(key, v, doc, unit))
                }
            },
        }
    }

    /// The number at `key`, if given.
    pub(crate) fn f64(&mut self, key: &str) -> Result<Option<f64>, RoadError> {
        self.choice(key, |v| v.parse::<f64>().ok())
    }
}

/// Parses the `iso8608` keys; `gd_n0` overrides `class`.
pub(crate) fn iso8608(p: &mut Pairs) -> Result<Iso8608, RoadError> {
    let d = Iso8608::default();
    let class = p.choice("class", IsoClass::from_letter)?;
    let gd_n0 = p.f64("gd_n0")?;
    let mut r = Iso8608 {
        psd: RoadPsd {
            gd_n0: gd_n0.unwrap_or_else(|| class.map_or(d.psd.gd_n0, IsoClass::gd_n0)),
            waviness: p.f64("w")?.unwrap_or(d.psd.waviness),
        },
        method: p
            .choice("method", IsoMethod::from_name)?
            .unwrap_or(d.method),
        seed: p
            .choice("seed", |v| v.parse::<u64>().ok())?
            .unwrap_or(d.seed),
        duration: p.f64("duration")?.unwrap_or(d.duration),
        fade: p.f64("fade")?.unwrap_or(d.fade),
        ..d
    };
    let band = p.choice("band", Band::from_name)?;
    let (n_min, n_max) = (p.f64("n_min")?, p.f64("n_max")?);
    let (f_min, f_max) = (p.f64("f_min")?, p.f64("f_max")?);
    let spatial = n_min.is_some() || n_max.is_some();
    let temporal = f_min.is_some() || f_max.is_some();
    if let Some(b) = band.filter(|_| spatial || temporal) {
        return Err(RoadError::bad_value(
            "band",
            b.name(),
            "either band or the band's edges (n_min, n_max or f_min, f_max), not both",
            "-",
        ));
    }
    if spatial && temporal {
        return Err(RoadError::bad_value(
            if f_min.is_some() { "f_min" } else { "f_max" },
            f_min.or(f_max).unwrap_or_default(),
            "a temporal band replaces n_min and n_max: give f_min and f_max, or n_min and n_max",
            "Hz",
        ));
    }
    let h = &mut r.harmonic;
    if let Some(b) = band {
        *h = b.apply(h);
    }
    h.n_min = n_min.unwrap_or(h.n_min);
    h.n_max = n_max.unwrap_or(h.n_max);
    h.f_min = f_min.or(h.f_min);
    h.f_max = f_max.or(h.f_max);
    h.harmonics = p
        .choice("harmonics", |v| v.parse::<usize>().ok())?
        .unwrap_or(h.harmonics);
    h.spacing = p
        .choice("spacing", Spacing::from_name)?
        .unwrap_or(h.spacing);
    let fp = &mut r.filtered;
    fp.n00 = p.f64("n00")?.unwrap_or(fp.n00);
    fp.f0 = p.f64("f0")?.or(fp.f0);
    fp.dt = p.f64("dt")?.unwrap_or(fp.dt);
    r.validate()?;
    Ok(r)
}

/// Writes an `iso8608` spec: class (or gd_n0), method and seed always, other keys if not default.
pub(crate) fn write_iso8608(f: &mut fmt::Formatter<'_>, r: &Iso8608) -> fmt::Result {
    let d = Iso8608::default();
    match IsoClass::from_gd_n0(r.psd.gd_n0) {
        Some(c) => write!(f, "iso8608:class={}", c.letter())?,
        None => write!(f, "iso8608:gd_n0={}", r.psd.gd_n0)?,
    }
    write!(f, ",method={},seed={}", r.method.name(), r.seed)?;
    let mut num = |k: &str, v: f64, dv: f64| {
        if v.to_bits() != dv.to_bits() {
            write!(f, ",{k}={v}")
        } else {
            Ok(())
        }
    };
    num("w", r.psd.waviness, d.psd.waviness)?;
    num("n_min", r.harmonic.n_min, d.harmonic.n_min)?;
    num("n_max", r.harmonic.n_max, d.harmonic.n_max)?;
    num("n00", r.filtered.n00, d.filtered.n00)?;
    num("dt", r.filtered.dt, d.filtered.dt)?;
    num("duration", r.duration, d.duration)?;
    num("fade", r.fade, d.fade)?;
    if Band::of(&r.harmonic) == Some(Band::Paper) {
        write!(f, ",band=paper")?;
    } else if let (Some(lo), Some(hi)) = (r.harmonic.f_min, r.harmonic.f_max) {
        write!(f, ",f_min={lo},f_max={hi}")?;
    }
    if r.harmonic.harmonics != d.harmonic.harmonics {
        write!(f, ",harmonics={}", r.harmonic.harmonics)?;
    }
    if r.harmonic.spacing != d.harmonic.spacing {
        write!(f, ",spacing={}", r.harmonic.spacing.name())?;
    }
    if let Some(f0) = r.filtered.f0 {
        write!(f, ",f0={f0}")?;
    }
    Ok(())
}

/// The sweep law named `name`, if any.
pub(crate) fn sweep_law(name: &str) -> Option<SweepLaw> {
    [SweepLaw::Linear, SweepLaw::Log]
        .into_iter()
        .find(|l| law_name(*l) == name)
}

/// The sweep law's name in specs.
pub(crate) fn law_name(law: SweepLaw) -> &'static str {
    match law {
        SweepLaw::Linear => "linear",
        SweepLaw::Log => "log",
    }
}
