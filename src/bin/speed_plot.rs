//! speed-plot: the README's speed figure and tables from several runs of the criterion benches.
//!
//! `tools/speed_runs.sh N` runs `cargo bench --bench raster` N times and appends each run's
//! medians to `docs/speed/runs.tsv` (run, benchmark, milliseconds); then
//! `cargo run --release --bin speed_plot -- docs/speed/runs.tsv docs/speed/speed.png` draws
//! time against triangles and against pixels (log–log, the median of the runs' medians with a
//! bar from the fastest run to the slowest, one line per thread count) and prints the tables.

use std::collections::BTreeMap;
use std::process::ExitCode;

use tiny_skia::{Color, Paint, PathBuilder, Pixmap, Rect, Stroke, Transform};
use tutor::text::{draw_text, measure};

/// Per (group, threads, x): every run's median in ms.
type Series = BTreeMap<(String, String, u64), Vec<f64>>;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [tsv, png] = args.as_slice() else {
        eprintln!("usage: speed-plot RUNS.tsv OUT.png");
        return ExitCode::FAILURE;
    };
    let text = match std::fs::read_to_string(tsv) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("error: {tsv}: {e}; make it with tools/speed_runs.sh");
            return ExitCode::FAILURE;
        }
    };
    let series = parse(&text);
    print!("{}", tables(&series));
    let panels = [
        ("triangles_700x700_phong", "time against triangles (bumpy sphere, 700×700, phong)", "triangles"),
        ("pixels_spot_phong", "time against pixels (Spot, phong)", "pixels"),
    ];
    let mut canvas = Pixmap::new(1200, 520).expect("a canvas");
    canvas.fill(Color::WHITE);
    for (k, (group, title, unit)) in panels.iter().enumerate() {
        panel(&mut canvas, 600.0 * k as f32, &series, group, title, unit);
    }
    match canvas.save_png(png) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {png}: {e}");
            ExitCode::FAILURE
        }
    }
}

/// Lines `run<TAB>group/function/x<TAB>ms`; others (the Spot shaders) are kept for the tables.
fn parse(text: &str) -> Series {
    let mut series = Series::new();
    for line in text.lines() {
        let cols: Vec<&str> = line.split('\t').collect();
        let [_, name, ms] = cols.as_slice() else { continue };
        let Some(ms) = ms.parse::<f64>().ok().filter(|&ms| ms > 0.0) else { continue };
        let parts: Vec<&str> = name.split('/').collect();
        let (group, function, x) = match parts.as_slice() {
            [g, f, x] => (g.to_string(), f.to_string(), x.parse().unwrap_or(0)),
            [g, f] => (g.to_string(), f.to_string(), 0),
            _ => continue,
        };
        series.entry((group, function, x)).or_default().push(ms);
    }
    series
}

/// The median, the fastest and the slowest of some runs.
fn spread(runs: &[f64]) -> (f64, f64, f64) {
    let mut v = runs.to_vec();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    let median = if n % 2 == 1 { v[n / 2] } else { (v[n / 2 - 1] + v[n / 2]) / 2.0 };
    (median, v[0], v[n - 1])
}

/// Markdown tables: one row per benchmark, the median of the runs and their range.
fn tables(series: &Series) -> String {
    let mut out = String::new();
    let mut last = String::new();
    for ((group, function, x), runs) in series {
        if *group != last {
            out += &format!("\n{group}\n\n| benchmark | runs | median ms | range ms |\n|---|---|---|---|\n");
            last = group.clone();
        }
        let (m, lo, hi) = spread(runs);
        let name = if *x > 0 { format!("{function}/{x}") } else { function.clone() };
        out += &format!("| {name} | {} | {m:.2} | {lo:.2}–{hi:.2} |\n", runs.len());
    }
    out
}

fn paint(rgb: [u8; 3]) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color_rgba8(rgb[0], rgb[1], rgb[2], 255);
    p.anti_alias = true;
    p
}

/// One log–log panel `x0` pixels from the left: a line per thread count.
fn panel(canvas: &mut Pixmap, x0: f32, series: &Series, group: &str, title: &str, unit: &str) {
    let (left, top, w, h) = (x0 + 80.0, 50.0, 490.0, 400.0);
    draw_text(canvas, x0 + 20.0, 12.0, title, 18.0, [0, 0, 0, 255]);
    let points: Vec<(&String, u64, (f64, f64, f64))> = series
        .iter()
        .filter(|((g, _, x), _)| g == group && *x > 0)
        .map(|((_, f, x), runs)| (f, *x, spread(runs)))
        .collect();
    if points.is_empty() {
        draw_text(canvas, left, top + 20.0, "no runs of this group yet", 16.0, [120, 0, 0, 255]);
        return;
    }
    let lx = |v: f64| v.log10();
    let (mut xmin, mut xmax, mut ymin, mut ymax) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for (_, x, (_, lo, hi)) in &points {
        xmin = xmin.min(lx(*x as f64));
        xmax = xmax.max(lx(*x as f64));
        ymin = ymin.min(lx(*lo));
        ymax = ymax.max(lx(*hi));
    }
    let (xmin, xmax) = (xmin - 0.15, xmax + 0.15);
    let (ymin, ymax) = (ymin.floor(), ymax.ceil());
    let px = |x: f64| left + ((lx(x) - xmin) / (xmax - xmin)) as f32 * w;
    let py = |y: f64| top + h - ((lx(y) - ymin) / (ymax - ymin)) as f32 * h;
    let grey = paint([200, 200, 200]);
    let black = paint([0, 0, 0]);
    let thin = Stroke { width: 1.0, ..Stroke::default() };
    canvas.fill_rect(Rect::from_xywh(left, top + h, w, 1.0).unwrap(), &black, Transform::identity(), None);
    canvas.fill_rect(Rect::from_xywh(left, top, 1.0, h).unwrap(), &black, Transform::identity(), None);
    // Decades of milliseconds on y, of the unit on x.
    for e in ymin as i32..=ymax as i32 {
        let y = py(10f64.powi(e));
        canvas.fill_rect(Rect::from_xywh(left, y, w, 1.0).unwrap(), &grey, Transform::identity(), None);
        let label = format!("{} ms", tutor::figure::format_number(10f32.powi(e)));
        let (tw, _) = measure(&label, 14.0);
        draw_text(canvas, left - tw - 6.0, y - 8.0, &label, 14.0, [0, 0, 0, 255]);
    }
    for e in xmin.ceil() as i32..=xmax.floor() as i32 {
        let x = px(10f64.powi(e));
        canvas.fill_rect(Rect::from_xywh(x, top, 1.0, h).unwrap(), &grey, Transform::identity(), None);
        let label = format!("10^{e}");
        draw_text(canvas, x - 14.0, top + h + 6.0, &label, 14.0, [0, 0, 0, 255]);
    }
    draw_text(canvas, left + w / 2.0 - 30.0, top + h + 26.0, unit, 15.0, [0, 0, 0, 255]);
    let colours = [[31, 119, 180], [214, 39, 40], [44, 160, 44]];
    let mut functions: Vec<&String> = points.iter().map(|p| p.0).collect();
    functions.dedup();
    for (k, f) in functions.iter().enumerate() {
        let colour = colours[k % colours.len()];
        let line_paint = paint(colour);
        let mut line = PathBuilder::new();
        for (_, x, (m, lo, hi)) in points.iter().filter(|p| p.0 == *f) {
            let (cx, cy) = (px(*x as f64), py(*m));
            if line.is_empty() {
                line.move_to(cx, cy);
            } else {
                line.line_to(cx, cy);
            }
            // The range of the runs, and the median as a dot.
            let bar = Rect::from_ltrb(cx - 1.5, py(*hi), cx + 1.5, py(*lo).max(py(*hi) + 1.0)).unwrap();
            canvas.fill_rect(bar, &line_paint, Transform::identity(), None);
            if let Some(dot) = PathBuilder::from_circle(cx, cy, 4.0) {
                canvas.fill_path(
                    &dot,
                    &line_paint,
                    tiny_skia::FillRule::Winding,
                    Transform::identity(),
                    None,
                );
            }
        }
        if let Some(path) = line.finish() {
            canvas.stroke_path(
                &path,
                &line_paint,
                &Stroke { width: 2.0, ..thin.clone() },
                Transform::identity(),
                None,
            );
        }
        let label = match f.trim_end_matches("thread") {
            "1" => "1 thread".to_string(),
            n => format!("{n} threads"),
        };
        let rgba = [colour[0], colour[1], colour[2], 255];
        draw_text(canvas, left + 14.0, top + 8.0 + 20.0 * k as f32, &format!("— {label}"), 15.0, rgba);
    }
}
