//! A trace as text for the terminal and as one JSON object.

use serde::ser::{SerializeMap, SerializeSeq};
use serde::{Serialize, Serializer};

use super::{Step, Trace, Value};
use crate::varyings::Interpolation;

/// Width of the value names' column.
const KEY: usize = 16;
/// Width of the formula column's offset after a step's heading.
const HEADING: usize = 28;

/// The formula a lesson writes under `tag`, from the lessons themselves.
#[cfg(feature = "native")]
fn formula(tag: &str) -> Option<&'static str> {
    crate::lessons::all()
        .into_iter()
        .flat_map(|l| l.explanation().formulas)
        .find(|f| f.tag == tag)
        .map(|f| f.text)
}

/// The core has no lessons (they are native): its text names the tags alone.
#[cfg(not(feature = "native"))]
fn formula(_tag: &str) -> Option<&'static str> {
    None
}

/// A step's name or a value's name in the current language: the message
/// `trace-<kind>-<name with spaces as dashes>` when the catalogue has one, else the English
/// (the JSON form always keeps the English names; symbols such as `α β γ` stay as they are).
fn label(kind: &str, english: &str) -> String {
    let slug = english.replace(' ', "-");
    let plain = slug.starts_with(|c: char| c.is_ascii_alphabetic())
        && slug.chars().all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_');
    let key = format!("trace-{kind}-{slug}");
    if plain && crate::i18n::has(&key) {
        crate::t!(&key)
    } else {
        english.to_string()
    }
}

/// [`Step::heading`] in the current language.
fn heading(step: &Step) -> String {
    let name = label("step", step.name);
    match step.tag {
        Some(tag) => format!("{name} ({tag})"),
        None => name,
    }
}

fn mode_name(mode: Interpolation) -> &'static str {
    match mode {
        Interpolation::Naive => "naive",
        Interpolation::PerspectiveCorrect => "perspective-correct",
    }
}

/// A number for the terminal: six decimals, or scientific when tiny or huge.
pub(super) fn number(v: f32) -> String {
    let a = v.abs();
    if v.is_nan() {
        "NaN".into()
    } else if v.is_infinite() {
        if v > 0.0 { "+inf" } else { "-inf" }.into()
    } else if v == 0.0 || (1e-3..1e5).contains(&a) {
        format!("{v:.6}")
    } else {
        format!("{v:.4e}")
    }
}

/// A value on one line: `0.200000, 0.150000, 0.125000`, `yes`, `2210 2211 2300`; a matrix's
/// rows in brackets.
pub(super) fn inline(value: &Value) -> String {
    let yes = |b: bool| if b { crate::t!("trace-yes") } else { crate::t!("trace-no") };
    let numbers = |v: &[f32]| v.iter().map(|&x| number(x)).collect::<Vec<_>>().join(", ");
    match value {
        Value::Bool(b) => yes(*b).into(),
        Value::Bools(b) => b.iter().map(|&b| yes(b)).collect::<Vec<_>>().join(" "),
        Value::Int(i) => i.to_string(),
        Value::Ints(v) => v.iter().map(|i| i.to_string()).collect::<Vec<_>>().join(" "),
        Value::Number(x) => number(*x),
        Value::Vector(v) => numbers(v),
        Value::Rows(rows) => rows.iter().map(|r| format!("[{}]", numbers(r))).collect::<Vec<_>>().join(", "),
        Value::Text(t) => t.clone(),
    }
}

/// A vector with its numbers right-aligned in columns, for the aligned text.
fn aligned(v: &[f32]) -> String {
    let cells: Vec<String> = v.iter().map(|&x| format!("{:>12}", number(x))).collect();
    format!("({} )", cells.join(""))
}

/// A step as lines; its formula only the first time its tag comes (`shown` keeps track).
fn step_text(out: &mut Vec<String>, step: &Step, shown: &mut Vec<&'static str>) {
    let heading = heading(step);
    match step.tag.filter(|t| !shown.contains(t)).and_then(|t| formula(t).map(|f| (t, f))) {
        Some((tag, f)) => {
            shown.push(tag);
            out.push(format!("{}  {f}", crate::i18n::pad(&heading, HEADING)));
        }
        None => out.push(heading),
    }
    for (key, value) in &step.values {
        let lines: Vec<String> = match value {
            Value::Vector(v) => vec![aligned(v)],
            Value::Rows(rows) => rows.iter().map(|r| aligned(r)).collect(),
            other => vec![inline(other)],
        };
        for (k, line) in lines.iter().enumerate() {
            let key = if k == 0 { label("key", key) } else { String::new() };
            out.push(format!("  {} {line}", crate::i18n::pad(&key, KEY)));
        }
    }
}

/// The trace as text: a summary line, then every step headed by its name, tag and formula,
/// its values aligned, ending with the colour.
pub fn text(trace: &Trace) -> String {
    let (x, y) = trace.pixel;
    let (w, h) = trace.size;
    let [r, g, b] = trace.colour;
    let who = match trace.triangle {
        Some(t) => crate::t!("trace-covered-by", triangle = t),
        None => crate::t!("trace-not-covered"),
    };
    let mode = trace.interpolation.described();
    let rgb = format!("({r}, {g}, {b})");
    let summary = crate::t!(
        "trace-summary",
        x = x,
        y = y,
        w = w,
        h = h,
        shader = trace.shader.name(),
        mode = mode,
        who = who,
        rgb = rgb
    );
    let mut out = vec![summary, String::new()];
    let mut shown = Vec::new();
    for (k, step) in trace.steps.iter().enumerate() {
        // A blank line where one kind of step ends and the next begins.
        if k > 0 && trace.steps[k - 1].name != step.name {
            out.push(String::new());
        }
        step_text(&mut out, step, &mut shown);
    }
    out.join("\n")
}

/// A number in JSON: finite as itself (shortest f32 form), else `"inf"`, `"-inf"`, `"nan"`.
struct Num(f32);

impl Serialize for Num {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let v = self.0;
        if v.is_finite() {
            s.serialize_f32(v)
        } else if v.is_nan() {
            s.serialize_str("nan")
        } else {
            s.serialize_str(if v > 0.0 { "inf" } else { "-inf" })
        }
    }
}

fn nums(v: &[f32]) -> Vec<Num> {
    v.iter().map(|&x| Num(x)).collect()
}

impl Serialize for Value {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Value::Bool(b) => s.serialize_bool(*b),
            Value::Bools(b) => b.serialize(s),
            Value::Int(i) => s.serialize_i64(*i),
            Value::Ints(v) => v.serialize(s),
            Value::Number(x) => Num(*x).serialize(s),
            Value::Vector(v) => nums(v).serialize(s),
            Value::Rows(rows) => {
                let mut seq = s.serialize_seq(Some(rows.len()))?;
                for r in rows {
                    seq.serialize_element(&nums(r))?;
                }
                seq.end()
            }
            Value::Text(t) => s.serialize_str(t),
        }
    }
}

/// A step's values as a JSON object, in order.
struct Values<'a>(&'a [(&'static str, Value)]);

impl Serialize for Values<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in self.0 {
            map.serialize_entry(k, v)?;
        }
        map.end()
    }
}

#[derive(Serialize)]
struct JsonStep<'a> {
    stage: &'a str,
    tag: Option<&'a str>,
    function: Option<&'a str>,
    values: Values<'a>,
}

#[derive(Serialize)]
struct JsonTrace<'a> {
    pixel: [u32; 2],
    image: [u32; 2],
    shader: &'a str,
    interpolation: &'a str,
    covered: bool,
    triangle: Option<usize>,
    colour: [u8; 3],
    linear: Vec<Num>,
    stages: Vec<JsonStep<'a>>,
}

/// The trace as one JSON object: `pixel` [x, y] (row 0 at the top), `image` [width, height],
/// `shader`, `interpolation`, `covered`, `triangle` (or null), `colour` [r, g, b] as the 0–255
/// integers written to the PNG, `linear` (the float colour), and `stages`, each
/// `{"stage", "tag", "function", "values": {name: value, ..}}` in order. Numbers that are not
/// finite (a depth buffer's +∞) are the strings "inf", "-inf", "nan".
pub fn json(trace: &Trace) -> String {
    let doc = JsonTrace {
        pixel: [trace.pixel.0, trace.pixel.1],
        image: [trace.size.0, trace.size.1],
        shader: trace.shader.name(),
        interpolation: mode_name(trace.interpolation),
        covered: trace.covered,
        triangle: trace.triangle,
        colour: trace.colour,
        linear: nums(&trace.linear.to_array()),
        stages: trace
            .steps
            .iter()
            .map(|s| JsonStep {
                stage: s.name,
                tag: s.tag,
                function: s.function.map(|f| f.function()),
                values: Values(&s.values),
            })
            .collect(),
    };
    serde_json::to_string(&doc).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
}
