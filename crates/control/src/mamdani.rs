//! A general Mamdani inference engine that does not allocate when evaluated.

use crate::error::ControlError;
use crate::operators::Connective;
use crate::spec::MamdaniSpec;

/// A validated Mamdani system with preallocated scratch buffers.
///
/// Evaluation of one sample:
/// 1. each input is clamped to its universe [min, max] (MATLAB instead evaluates the membership
///    functions outside the universe and warns; clamping makes the end sets act as shoulders);
/// 2. each rule's firing strength is `weight · (μ₁ AND μ₂ …)` (or OR), skipping "don't care"
///    antecedents and using 1 − μ for negated ones;
/// 3. each rule's consequent set is implied (clipped or scaled) by its firing strength and the
///    results are aggregated per output on `resolution` evenly spaced points;
/// 4. the aggregated set is defuzzified. If no rule fires for an output (empty set), the output is
///    the midpoint of its universe, as in MATLAB; it is never NaN.
#[derive(Debug, Clone)]
pub struct Mamdani {
    spec: MamdaniSpec,
    /// Sample points, `resolution` per output.
    xs: Vec<f64>,
    /// Output membership values on the sample points, `resolution` per output term.
    out_mu: Vec<f64>,
    /// Index of each output's first term in the flat output-term list.
    out_first: Vec<usize>,
    /// Index of each input's first term in the flat input-term list.
    in_first: Vec<usize>,
    /// Scratch: membership degree of every input term.
    in_mu: Vec<f64>,
    /// Scratch: aggregated set, `resolution` per output.
    agg: Vec<f64>,
    /// Scratch: strongest firing of each output term (max-aggregation path).
    term_w: Vec<f64>,
    /// Support of each output term on the sample points: the index range outside which its
    /// membership is 0 (empty for a set that is 0 everywhere).
    support: Vec<std::ops::Range<usize>>,
    /// Scratch: the sample points of each output outside which the aggregate is 0.
    span: Vec<std::ops::Range<usize>>,
    /// Max aggregation and no negated consequent: aggregate per output term, not per rule.
    per_term: bool,
    /// The rules with their terms resolved to indices, in rule order.
    compiled: Vec<Compiled>,
}

/// A rule with its terms resolved to indices: what [`Mamdani::firing`] and the per-term
/// aggregation read.
#[derive(Debug, Clone)]
struct Compiled {
    /// Antecedents as (index of the input term, negated), "don't care" left out.
    antecedents: Vec<(usize, bool)>,
    /// Output terms of the positive consequents (indices into the flat output-term list).
    terms: Vec<usize>,
    weight: f64,
    connective: Connective,
}

impl Mamdani {
    /// Validates `spec` and preallocates everything evaluation needs.
    pub fn new(spec: MamdaniSpec) -> Result<Self, ControlError> {
        spec.validate()?;
        let res = spec.resolution;
        let first = |vars: &[crate::Variable]| {
            let mut acc = 0;
            vars.iter()
                .map(|v| {
                    let f = acc;
                    acc += v.terms.len();
                    f
                })
                .collect::<Vec<_>>()
        };
        let in_first = first(&spec.inputs);
        let out_first = first(&spec.outputs);
        let n_in_terms: usize = spec.inputs.iter().map(|v| v.terms.len()).sum();
        let mut xs = Vec::with_capacity(res * spec.outputs.len());
        let mut out_mu = Vec::new();
        for v in &spec.outputs {
            let [lo, hi] = v.range;
            let step = (hi - lo) / (res - 1) as f64;
            let start = xs.len();
            xs.extend((0..res).map(|j| {
                if j + 1 == res {
                    hi
                } else {
                    lo + step * j as f64
                }
            }));
            for t in &v.terms {
                // `+ 0.0` makes a −0 membership +0, so that no comparison below meets a
                // signed zero.
                out_mu.extend(xs[start..].iter().map(|&x| t.mf.eval(x) + 0.0));
            }
        }
        let n_out_terms: usize = spec.outputs.iter().map(|v| v.terms.len()).sum();
        let support = out_mu
            .chunks(res)
            .map(|mu| match mu.iter().position(|&m| m != 0.0) {
                Some(first) => first..res - mu.iter().rev().position(|&m| m != 0.0).unwrap_or(0),
                None => 0..0,
            })
            .collect();
        let per_term = spec.agg_method == crate::AggMethod::Max
            && spec
                .rules
                .iter()
                .all(|r| r.consequents.iter().all(|&k| k >= 0));
        let compiled = spec
            .rules
            .iter()
            .map(|r| Compiled {
                antecedents: (r.antecedents.iter().enumerate())
                    .filter(|&(_, &k)| k != 0)
                    .map(|(i, &k)| (in_first[i] + k.unsigned_abs() as usize - 1, k < 0))
                    .collect(),
                terms: (r.consequents.iter().enumerate())
                    .filter(|&(_, &k)| k > 0)
                    .map(|(o, &k)| out_first[o] + k as usize - 1)
                    .collect(),
                weight: r.weight,
                connective: r.connective,
            })
            .collect();
        Ok(Self {
            compiled,
            agg: vec![0.0; res * spec.outputs.len()],
            term_w: vec![0.0; n_out_terms],
            support,
            span: vec![0..res; spec.outputs.len()],
            per_term,
            in_mu: vec![0.0; n_in_terms],
            spec,
            xs,
            out_mu,
            out_first,
            in_first,
        })
    }

    /// The system this engine evaluates.
    pub fn spec(&self) -> &MamdaniSpec {
        &self.spec
    }

    /// Number of inputs.
    pub fn num_inputs(&self) -> usize {
        self.spec.inputs.len()
    }

    /// Number of outputs.
    pub fn num_outputs(&self) -> usize {
        self.spec.outputs.len()
    }

    /// Sample points and aggregated set of output `o` from the last evaluation (for plots).
    pub fn aggregated(&self, o: usize) -> (&[f64], &[f64]) {
        let r = self.spec.resolution;
        let span = o * r..(o + 1) * r;
        (&self.xs[span.clone()], &self.agg[span])
    }

    /// Evaluates the system: `inputs` (one per input, NaN rejected) into `outputs` (one per
    /// output). Does not allocate unless it returns an error.
    pub fn evaluate(&mut self, inputs: &[f64], outputs: &mut [f64]) -> Result<(), ControlError> {
        self.check_lengths(inputs.len(), outputs.len())?;
        for (i, (v, &x)) in self.spec.inputs.iter().zip(inputs).enumerate() {
            if x.is_nan() {
                return Err(ControlError::invalid(
                    format!("input '{}' value", v.name),
                    x,
                    "a number (values outside the universe are clamped)",
                    "check the sensor signal",
                ));
            }
            let x = x.clamp(v.range[0], v.range[1]);
            for (k, t) in v.terms.iter().enumerate() {
                self.in_mu[self.in_first[i] + k] = t.mf.eval(x);
            }
        }
        // Clear what the last evaluation may have set: each output's span.
        let res = self.spec.resolution;
        for (o, span) in self.span.iter_mut().enumerate() {
            self.agg[o * res + span.start..o * res + span.end].fill(0.0);
            *span = 0..res;
        }
        if self.per_term {
            self.aggregate_per_term();
        } else {
            self.aggregate_per_rule();
        }
        for (o, out) in outputs.iter_mut().enumerate() {
            // Outside its span the aggregate is 0, which adds nothing to any sum of the
            // defuzzification and is never a maximum of a nonempty set: the same bits.
            let (xs, mu) = self.aggregated(o);
            let span = self.span[o].clone();
            let [lo, hi] = self.spec.outputs[o].range;
            let crisp = self
                .spec
                .defuzz
                .apply(&xs[span.clone()], &mu[span])
                .filter(|v| v.is_finite());
            *out = crisp.unwrap_or(0.5 * lo + 0.5 * hi);
        }
        Ok(())
    }

    /// Generic aggregation: every rule's implied set into the aggregate, point by point.
    fn aggregate_per_rule(&mut self) {
        let res = self.spec.resolution;
        for (rule, compiled) in self.spec.rules.iter().zip(&self.compiled) {
            let w = rule.weight * self.firing(compiled);
            if w <= 0.0 {
                continue;
            }
            for (o, &k) in rule.consequents.iter().enumerate() {
                if k == 0 {
                    continue;
                }
                let term = self.out_first[o] + k.unsigned_abs() as usize - 1;
                let set = &self.out_mu[term * res..(term + 1) * res];
                let agg = &mut self.agg[o * res..(o + 1) * res];
                for (a, &m) in agg.iter_mut().zip(set) {
                    let m = if k > 0 { m } else { 1.0 - m };
                    *a = self
                        .spec
                        .agg_method
                        .apply(*a, self.spec.imp_method.apply(w, m));
                }
            }
        }
    }

    /// Max aggregation with min or product implication, both monotone in the firing strength:
    /// `max_r imp(w_r, μ_c(x)) = imp(max_r w_r, μ_c(x))` over the rules sharing consequent c,
    /// exactly also in floating point. So each output term is implied once, by its strongest
    /// rule: 7 sets per output instead of 49 for the paper's table, with identical results.
    fn aggregate_per_term(&mut self) {
        let res = self.spec.resolution;
        self.term_w.fill(0.0);
        for rule in &self.compiled {
            let w = rule.weight * self.firing(rule);
            if w <= 0.0 {
                continue;
            }
            for &term in &rule.terms {
                self.term_w[term] = self.term_w[term].max(w);
            }
        }
        // Each set is implied on its support only: elsewhere imp(w, 0) = 0 leaves the
        // aggregate (≥ 0) as it is.
        for (o, v) in self.spec.outputs.iter().enumerate() {
            let agg = &mut self.agg[o * res..(o + 1) * res];
            let mut span = res..0;
            for t in 0..v.terms.len() {
                let term = self.out_first[o] + t;
                let w = self.term_w[term];
                let on = self.support[term].clone();
                if w <= 0.0 || on.is_empty() {
                    continue;
                }
                span = span.start.min(on.start)..span.end.max(on.end);
                let set = &self.out_mu[term * res + on.start..term * res + on.end];
                let pairs = agg[on].iter_mut().zip(set);
                // `ImpMethod::apply` and `f64::max` as plain comparisons, which vectorise to
                // one min and one max per point: neither operand is NaN (w > 0 and the sets
                // are finite) or −0 (a ≥ +0, m ≥ +0), so they give the bits of `f64::min`
                // and `f64::max`.
                let max = |a: f64, x: f64| if x > a { x } else { a };
                match self.spec.imp_method {
                    crate::ImpMethod::Min => pairs.for_each(|(a, &m)| {
                        *a = max(*a, if m < w { m } else { w });
                    }),
                    crate::ImpMethod::Prod => pairs.for_each(|(a, &m)| *a = max(*a, w * m)),
                }
            }
            self.span[o] = if span.is_empty() { 0..0 } else { span };
        }
    }

    /// Combined antecedent degree of one rule, before its weight.
    fn firing(&self, rule: &Compiled) -> f64 {
        let degree = |&(i, negated): &(usize, bool)| {
            let mu = self.in_mu[i];
            if negated { 1.0 - mu } else { mu }
        };
        let terms = rule.antecedents.iter().map(degree);
        match rule.connective {
            Connective::And => terms.fold(1.0, |acc, d| self.spec.and_method.apply(acc, d)),
            Connective::Or => terms.fold(0.0, |acc, d| self.spec.or_method.apply(acc, d)),
        }
    }

    fn check_lengths(&self, n_in: usize, n_out: usize) -> Result<(), ControlError> {
        for (what, got, want) in [
            ("number of input values", n_in, self.num_inputs()),
            ("number of output slots", n_out, self.num_outputs()),
        ] {
            if got != want {
                return Err(ControlError::invalid(
                    what,
                    got,
                    format!("exactly {want}"),
                    "pass one value per variable",
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The per-term path, which implies each set on its support only and defuzzifies over
    /// the sets that fired, gives bit-identical outputs and aggregated sets to the per-rule
    /// path over the whole universe, for every implication and defuzzification.
    #[test]
    fn per_term_aggregation_is_exact() {
        use crate::Defuzz::*;
        let methods = [
            Centroid,
            Bisector,
            MeanOfMaximum,
            SmallestOfMaximum,
            LargestOfMaximum,
        ];
        for (imp, defuzz) in [crate::ImpMethod::Min, crate::ImpMethod::Prod]
            .into_iter()
            .flat_map(|imp| methods.map(|d| (imp, d)))
        {
            let mut spec = crate::paper_spec(101).unwrap();
            spec.imp_method = imp;
            spec.defuzz = defuzz;
            let mut fast = Mamdani::new(spec).unwrap();
            assert!(fast.per_term);
            let mut slow = fast.clone();
            slow.per_term = false;
            let (mut a, mut b) = ([0.0; 3], [0.0; 3]);
            for i in 0..=40 {
                for j in 0..=40 {
                    let x = [-3.5 + 7.0 * i as f64 / 40.0, -3.5 + 7.0 * j as f64 / 40.0];
                    fast.evaluate(&x, &mut a).unwrap();
                    slow.evaluate(&x, &mut b).unwrap();
                    assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits), "at {x:?}");
                    for o in 0..3 {
                        assert_eq!(fast.aggregated(o), slow.aggregated(o), "at {x:?}");
                    }
                }
            }
        }
    }
}
