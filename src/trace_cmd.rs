//! `tutor trace X Y`: one pixel's story — every stage of the frame `tutor render` draws with
//! the same flags, at one pixel — as text, as JSON, or as an annotated close-up.

use std::path::PathBuf;

use anyhow::Context;

use std::time::Duration;

use crate::games101::render_with;
use crate::learner::Functions;
use crate::practice::within;
use crate::render_cmd::{load, RenderFlags};
use crate::render_cmd::{stages_line, written_within};
use crate::report::{png_bytes, write_atomic};
use crate::stages::{Reference, Stages};
use crate::trace::{closeup, first_difference, json, outside, text, trace, Trace};

/// What to trace.
#[derive(Clone, Debug, clap::Args)]
pub struct TraceArgs {
    /// The pixel's column, 0 at the left.
    #[arg(value_name = "X", allow_negative_numbers = true)]
    pub x: String,
    /// The pixel's row, 0 at the top (as the written PNG and `tutor diff` count rows).
    #[arg(value_name = "Y", allow_negative_numbers = true)]
    pub y: String,
    /// Which frame: the flags of `tutor render`.
    #[command(flatten)]
    pub flags: RenderFlags,
    /// Print the trace as one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
    /// Also write an annotated close-up of the pixel: the frame around it enlarged, the
    /// triangles, the pixel centre and the shading vectors.
    #[arg(short, long, value_name = "CLOSEUP.png")]
    pub out: Option<PathBuf>,
    /// Trace your own stages from learner/ beside the reference's, and name the first stage
    /// whose output differs.
    #[arg(long)]
    pub mine: bool,
}

/// What a trace printed and wrote.
pub struct TraceOutput {
    /// The trace.
    pub trace: Trace,
    /// What to print: the text, or the JSON.
    pub text: String,
    /// The close-up written, if one was asked for.
    pub written: Option<PathBuf>,
}

/// A pixel coordinate as typed: a whole number, or a one-line error saying what it is.
fn coordinate(name: &str, typed: &str, what: &str) -> anyhow::Result<i64> {
    typed
        .trim()
        .parse::<i64>()
        .map_err(|_| anyhow::anyhow!(crate::t!("error-coordinate", name = name, what = what, typed = typed)))
}

/// Loads the inputs, traces the pixel — with the reference's stages, or with the learner's
/// `functions` beside the reference's, within `limit` — and writes the close-up if asked.
pub fn run(args: &TraceArgs, functions: Option<Functions>, limit: Duration) -> anyhow::Result<TraceOutput> {
    match functions {
        None => run_with(args, &Reference),
        Some(functions) => run_mine(args, functions, limit),
    }
}

/// `tutor trace --mine`: the learner's trace, the reference's, and the first difference.
fn run_mine(args: &TraceArgs, functions: Functions, limit: Duration) -> anyhow::Result<TraceOutput> {
    let mine = written_within(functions, limit)?;
    let reference = run_with(&TraceArgs { out: None, ..args.clone() }, &Reference)?;
    let (args_owned, stages) = (args.clone(), mine);
    let yours = within(limit, move || run_with(&args_owned, &stages).map_err(|e| format!("{e:#}")))
        .map_err(|caught| anyhow::anyhow!(caught.message()))?
        .map_err(|e| anyhow::anyhow!(e))?;
    let difference = first_difference(&yours.trace, &reference.trace);
    let printed = if args.json {
        let parse = |s: &str| serde_json::from_str::<serde_json::Value>(s).unwrap_or(serde_json::Value::Null);
        let first = difference.as_ref().map(|d| {
            serde_json::json!({
                "stage": d.step, "function": d.function.map(|f| f.function()),
                "value": d.value, "yours": d.yours, "reference": d.reference, "line": d.to_string()
            })
        });
        let theirs: Vec<&str> = mine.theirs().iter().map(|s| s.function()).collect();
        serde_json::json!({
            "yours": parse(&yours.text), "reference": parse(&reference.text),
            "your_stages": theirs, "first_difference": first,
        })
        .to_string()
    } else {
        let verdict = match &difference {
            Some(d) => d.to_string(),
            None => crate::t!("trace-no-difference"),
        };
        format!(
            "{}\n{verdict}\n\n{}\n{}\n\n{}\n{}\n\n{verdict}",
            stages_line(&mine),
            crate::t!("trace-heading-yours"),
            yours.text,
            crate::t!("trace-heading-reference"),
            reference.text
        )
    };
    Ok(TraceOutput { trace: yours.trace, text: printed, written: yours.written })
}

/// Traces with `stages` and writes the close-up if asked.
fn run_with<S: Stages + ?Sized>(args: &TraceArgs, stages: &S) -> anyhow::Result<TraceOutput> {
    let x = coordinate("X", &args.x, &crate::t!("error-coordinate-column"))?;
    let y = coordinate("Y", &args.y, &crate::t!("error-coordinate-row"))?;
    let frame = args.flags.frame();
    let size = crate::render_cmd::check_frame_size((frame.width, frame.height))?;
    if !(0..size.0 as i64).contains(&x) || !(0..size.1 as i64).contains(&y) {
        return Err(outside(x, y, size).into());
    }
    let loaded = load(&args.flags)?;
    let shader = args.flags.shader;
    let t = trace(stages, shader, loaded.inputs(), &frame, (x as u32, y as u32))?;
    let written = match &args.out {
        Some(out) => {
            let rendered = render_with(stages, shader, loaded.inputs(), &frame)?;
            let img = closeup(&t, &rendered.framebuffer.to_image());
            write_atomic(out, &png_bytes(&img)).context(crate::t!("error-closeup-not-written"))?;
            Some(out.clone())
        }
        None => None,
    };
    let mut printed = if args.json { json(&t) } else { text(&t) };
    if let (Some(out), false) = (&written, args.json) {
        printed.push_str(&format!("\n\n{}", crate::t!("trace-wrote-closeup", path = out.display())));
    }
    Ok(TraceOutput { trace: t, text: printed, written })
}
