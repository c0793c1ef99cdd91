//! Two traces of the same pixel, step by step: the first step whose output differs, for
//! `tutor trace --mine` (the learner's stages against the reference's).

use std::fmt;

use super::report::inline;
use super::{Step, Trace, Value};
use crate::stages::Stage;

/// How far apart two numbers may be: 1e-4 of the larger magnitude in the value they belong to
/// (a vector's largest component, a matrix's largest entry), so rounding never counts and a
/// near-zero component of a unit vector is not held to a relative tolerance of its own.
const RELATIVE: f32 = 1e-4;

/// The first step at which two traces differ.
#[derive(Clone, Debug, PartialEq)]
pub struct Difference {
    /// The step's heading, e.g. `perspective weights (3.2)`.
    pub step: String,
    /// The stage function that computes it, if a learner writes one.
    pub function: Option<Stage>,
    /// The value that differs, e.g. `weights`, with its triangle: `weights of triangle 4411`.
    pub value: String,
    /// Its value in the first trace.
    pub yours: String,
    /// Its value in the second.
    pub reference: String,
}

impl fmt::Display for Difference {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        let line = crate::t!(
            "trace-first-difference",
            step = &self.step,
            yours = &self.yours,
            reference = &self.reference,
            value = &self.value
        );
        f.write_str(&line)
    }
}

/// The numbers of a value, if it has any.
fn numbers(v: &Value) -> Option<Vec<f32>> {
    match v {
        Value::Number(x) => Some(vec![*x]),
        Value::Vector(v) => Some(v.clone()),
        Value::Rows(rows) => Some(rows.concat()),
        _ => None,
    }
}

/// Whether two values agree: numbers within [`RELATIVE`] of the value's size, everything else
/// exactly.
fn same(a: &Value, b: &Value) -> bool {
    match (numbers(a), numbers(b)) {
        (Some(x), Some(y)) => {
            if x.len() != y.len() {
                return false;
            }
            let scale = x.iter().chain(&y).filter(|v| v.is_finite()).fold(0.0f32, |m, v| m.max(v.abs()));
            x.iter()
                .zip(&y)
                .all(|(&p, &q)| p == q || (p.is_nan() && q.is_nan()) || (p - q).abs() <= RELATIVE * scale)
        }
        _ => a == b,
    }
}

fn shown(v: Option<&Value>) -> String {
    v.map_or("nothing".into(), inline)
}

/// Which triangle a step is about, to name it: `of triangle 4411`.
fn about(step: &Step) -> String {
    match (step.get("triangle"), step.get("light")) {
        (Some(Value::Int(t)), _) => format!(" of triangle {t}"),
        (_, Some(Value::Int(l))) => format!(" of light {l}"),
        _ => String::new(),
    }
}

/// The first value of two steps (the same kind of step) that differs.
fn step_difference(yours: &Step, reference: &Step) -> Option<Difference> {
    let keys = reference.values.iter().map(|(k, _)| *k).chain(yours.values.iter().map(|(k, _)| *k));
    for key in keys {
        let (a, b) = (yours.get(key), reference.get(key));
        let differ = match (a, b) {
            (Some(a), Some(b)) => !same(a, b),
            _ => true,
        };
        if differ {
            return Some(Difference {
                step: reference.heading(),
                function: reference.function,
                value: format!("{key}{}", about(reference)),
                yours: shown(a),
                reference: shown(b),
            });
        }
    }
    None
}

/// The first step whose output differs between `yours` and `reference` (traces of the same
/// pixel): numbers beyond 1e-4 relative, anything else at all. Steps are compared in order;
/// where the lists part (another triangle covers the pixel, say), the step that parts them is
/// the difference — so when the winning triangle differs, it is named in coverage or in the
/// depth test. `None` when every step agrees.
pub fn first_difference(yours: &Trace, reference: &Trace) -> Option<Difference> {
    let n = yours.steps.len().max(reference.steps.len());
    for k in 0..n {
        match (yours.steps.get(k), reference.steps.get(k)) {
            (Some(a), Some(b)) if a.name == b.name && a.tag == b.tag => {
                if let Some(d) = step_difference(a, b) {
                    return Some(d);
                }
            }
            (a, b) => {
                let Some(named) = b.or(a) else { break };
                let describe = |s: Option<&Step>| match s {
                    Some(s) => format!("{}{}", s.heading(), about(s)),
                    None => "nothing".into(),
                };
                return Some(Difference {
                    step: named.heading(),
                    function: named.function,
                    value: "the step itself".into(),
                    yours: describe(a),
                    reference: describe(b),
                });
            }
        }
    }
    None
}
