//! The figures that follow one line of pixels: u along a row and a column (naive, corrected,
//! exact), and why dividing by w works (1/Z is straight along a column, Z is not).

use crate::t;
use glam::{DVec2, DVec3, Vec2};
use image::RgbaImage;

use super::chart::{Chart, Mark, Series};
use super::figures::PlaneRun;
use super::measure::{in_texels, Line};
use super::scene::with_sky;
use crate::figure::{format_number, panels, Panel};
use crate::lesson::{Figure, Number};
use crate::overlay::{Overlay, Style};

/// One covered pixel of a line.
pub struct LinePoint {
    /// Its position along the line: pixel-centre x of a row, y of a column.
    pub t: f32,
    /// (3.1) naive u.
    pub naive: f32,
    /// (3.2) corrected u.
    pub correct: f32,
    /// The ray–plane u.
    pub exact_u: f64,
    /// The ray–plane view depth.
    pub exact_z: f64,
    /// (3.3) The rasterizer's view depth Z.
    pub z: f32,
    /// α·w0 + β·w1 + γ·w2, w interpolated naively.
    pub naive_w: f32,
    /// The winning triangle.
    pub triangle: usize,
}

/// The covered pixels of `line` on the corrected render, with their exact values.
pub fn line_points(run: &PlaneRun, line: Line) -> Vec<LinePoint> {
    let r = run.correct;
    line.pixels(r.fb.width, r.fb.height)
        .into_iter()
        .filter_map(|(x, y)| {
            let s = r.at(x, y)?;
            let exact = run.scene.exact(x, y)?;
            let t = match line {
                Line::Row(_) => x as f32 + 0.5,
                Line::Column(_) => y as f32 + 0.5,
            };
            Some(LinePoint {
                t,
                naive: s.uv_naive.x,
                correct: s.uv_correct.x,
                exact_u: exact.uv.x,
                exact_z: exact.view_depth,
                z: s.view_depth,
                naive_w: s.naive_depth,
                triangle: s.triangle,
            })
        })
        .collect()
}

/// Where along the line the winning triangle changes.
fn diagonal_crossings(points: &[LinePoint]) -> Vec<f32> {
    points.windows(2).filter(|p| p[0].triangle != p[1].triangle).map(|p| (p[0].t + p[1].t) / 2.0).collect()
}

/// Naive curves: orange. Corrected: thick cyan. Exact: white dots on top.
const NAIVE: Style = Style::solid([255, 140, 50, 255], 2.5);
const CORRECT: Style = Style::solid([80, 200, 255, 255], 3.5);
const EXACT: Style = Style::solid([255, 255, 255, 255], 1.8);

fn axis_name(line: Line) -> String {
    match line {
        Line::Row(y) => t!("lesson3-label-axis-row", y = y),
        Line::Column(x) => t!("lesson3-label-axis-column", x = x),
    }
}

/// The u chart of one line.
fn u_chart(points: &[LinePoint], line: Line, size: (u32, u32)) -> RgbaImage {
    let along = |f: &dyn Fn(&LinePoint) -> f32| points.iter().map(|p| Vec2::new(p.t, f(p))).collect();
    Chart {
        size,
        x_label: axis_name(line),
        y_label: "u".into(),
        series: vec![
            Series {
                label: t!("lesson3-label-naive-short"),
                points: along(&|p| p.naive),
                style: NAIVE,
                mark: Mark::Line,
            },
            Series {
                label: t!("lesson3-label-corrected"),
                points: along(&|p| p.correct),
                style: CORRECT,
                mark: Mark::Line,
            },
            Series {
                label: t!("lesson3-label-exact"),
                points: along(&|p| p.exact_u as f32),
                style: EXACT,
                mark: Mark::Dots(6),
            },
        ],
        x_marks: diagonal_crossings(points).into_iter().map(|t| (t, t!("lesson3-label-diagonal"))).collect(),
    }
    .draw()
}

fn max_error(points: &[LinePoint], f: impl Fn(&LinePoint) -> f32) -> f64 {
    points.iter().map(|p| (f(p) as f64 - p.exact_u).abs()).fold(0.0, f64::max)
}

/// Figure 3: u along a row and along a column, beside the two lines on the picture.
pub fn scanlines(run: &PlaneRun) -> Figure {
    let (row, column) = (run.row, run.column);
    let (row_pts, col_pts) = (line_points(run, row), line_points(run, column));
    let r = run.correct;
    let mut o = Overlay::from_image(&with_sky(r), 1);
    o.text_size = 13.0;
    let on_picture = |o: &mut Overlay, points: &[LinePoint], at: &dyn Fn(f32) -> Vec2| {
        if let (Some(a), Some(b)) = (points.first(), points.last()) {
            o.segment(at(a.t), at(b.t), Style::MARK);
        }
        for t in diagonal_crossings(points) {
            o.ring(at(t), 5.0, Style::EDGE);
        }
    };
    if let (Line::Row(y), Line::Column(x)) = (row, column) {
        on_picture(&mut o, &row_pts, &|t| Vec2::new(t, y as f32 + 0.5));
        on_picture(&mut o, &col_pts, &|t| Vec2::new(x as f32 + 0.5, t));
    }
    let lines_name = match (row, column) {
        (Line::Row(y), Line::Column(x)) => t!("lesson3-label-red-row-column", y = y, x = x),
        _ => t!("lesson3-label-red-lines"),
    };
    let size = (r.fb.width.max(300), r.fb.height.max(225));
    let (row_naive, col_naive) = (max_error(&row_pts, |p| p.naive), max_error(&col_pts, |p| p.naive));
    let correct = max_error(&row_pts, |p| p.correct).max(max_error(&col_pts, |p| p.correct));
    let texels = |e: f64| format_number(in_texels(DVec2::new(e, 0.0), run.texels) as f32);
    let picture = panels(
        &[
            Panel::new(o.into_image(), lines_name),
            Panel::new(u_chart(&row_pts, row, size), t!("lesson3-label-u-row")),
            Panel::new(u_chart(&col_pts, column, size), t!("lesson3-label-u-column")),
        ],
        3,
    );
    Figure::png(
        "lesson3_scanlines.png",
        t!("lesson3-figure-scanlines-title"),
        t!(
            "lesson3-figure-scanlines-caption",
            row = format_number(row_naive as f32),
            rowtexels = texels(row_naive),
            column = format_number(col_naive as f32),
            columntexels = texels(col_naive),
            corrected = format_number(correct as f32)
        ),
        &["3.1", "3.2"],
        vec![
            Number::new(
                t!("lesson3-number-naive-row"),
                t!("lesson3-uv", uv = format_number(row_naive as f32)),
            ),
            Number::new(
                t!("lesson3-number-naive-column"),
                t!("lesson3-uv", uv = format_number(col_naive as f32)),
            ),
            Number::new(
                t!("lesson3-number-corrected-both"),
                t!("lesson3-uv", uv = format_number(correct as f32)),
            ),
        ],
        picture,
    )
}

/// The largest distance of `f` along the line from the straight line through its ends, as a
/// share of its range: 0 for anything affine in screen position.
pub fn bend(points: &[(f64, f64)], f: impl Fn(f64, f64) -> f64) -> f64 {
    let (Some(&a), Some(&b)) = (points.first(), points.last()) else { return 0.0 };
    let (fa, fb) = (f(a.0, a.1), f(b.0, b.1));
    points
        .iter()
        .map(|&(t, v)| ((f(t, v) - fa) / (fb - fa) - (t - a.0) / (b.0 - a.0)).abs())
        .fold(0.0, f64::max)
}

const CHORD: Style = Style::solid([150, 150, 150, 255], 1.5);

/// Figure 4: along the column, 1/Z is affine in screen y and Z is not (3.5).
pub fn why(run: &PlaneRun) -> Figure {
    let column = run.column;
    let points = line_points(run, column);
    let (Some(a), Some(b)) = (points.first(), points.last()) else {
        return Figure::png(
            "lesson3_why.png",
            t!("lesson3-figure-why-title-short"),
            t!("lesson3-figure-why-empty"),
            &["3.5"],
            vec![],
            RgbaImage::new(1, 1),
        );
    };
    let along = |f: &dyn Fn(&LinePoint) -> f64| -> Vec<Vec2> {
        points.iter().map(|p| Vec2::new(p.t, f(p) as f32)).collect()
    };
    let chord =
        |f: &dyn Fn(&LinePoint) -> f64| vec![Vec2::new(a.t, f(a) as f32), Vec2::new(b.t, f(b) as f32)];
    let marks: Vec<(f32, String)> =
        diagonal_crossings(&points).into_iter().map(|t| (t, t!("lesson3-label-diagonal"))).collect();
    let size = ((run.correct.fb.width.max(300) as f32 * 1.3) as u32, run.correct.fb.height.max(225) + 40);
    let z_chart = Chart {
        size,
        x_label: axis_name(column),
        y_label: t!("lesson3-label-z-view-units"),
        series: vec![
            Series {
                label: t!("lesson3-label-chord"),
                points: chord(&|p| p.exact_z),
                style: CHORD,
                mark: Mark::Line,
            },
            Series {
                label: t!("lesson3-label-naive-w"),
                points: along(&|p| p.naive_w as f64),
                style: NAIVE,
                mark: Mark::Line,
            },
            Series {
                label: "Z (3.3)".into(),
                points: along(&|p| p.z as f64),
                style: CORRECT,
                mark: Mark::Line,
            },
            Series {
                label: t!("lesson3-label-exact"),
                points: along(&|p| p.exact_z),
                style: EXACT,
                mark: Mark::Dots(6),
            },
        ],
        x_marks: marks.clone(),
    };
    let inv_chart = Chart {
        size,
        x_label: axis_name(column),
        y_label: t!("lesson3-label-inv-z-units"),
        series: vec![
            Series {
                label: t!("lesson3-label-chord"),
                points: chord(&|p| 1.0 / p.exact_z),
                style: CHORD,
                mark: Mark::Line,
            },
            Series {
                label: "α/w0 + β/w1 + γ/w2 (3.5)".into(),
                points: along(&|p| 1.0 / p.z as f64),
                style: CORRECT,
                mark: Mark::Line,
            },
            Series {
                label: t!("lesson3-label-exact"),
                points: along(&|p| 1.0 / p.exact_z),
                style: EXACT,
                mark: Mark::Dots(6),
            },
        ],
        x_marks: marks.clone(),
    };
    let marks_u = marks;
    let depths: Vec<(f64, f64)> = points.iter().map(|p| (p.t as f64, p.exact_z)).collect();
    // (3.5) 1/Z is affine along the column (bend ≈ 0); Z is not.
    let z_bend = bend(&depths, |_, z| z);
    let inv_bend = bend(&depths, |_, z| 1.0 / z);
    let us: Vec<(f64, f64)> = points.iter().map(|p| (p.t as f64, p.exact_u / p.exact_z)).collect();
    let u_bend = bend(&points.iter().map(|p| (p.t as f64, p.exact_u)).collect::<Vec<_>>(), |_, u| u);
    let u_over_z_bend = bend(&us, |_, v| v);
    // The same for the attribute itself: u bends along the column, u/Z is straight.
    let u_chart = Chart {
        size,
        x_label: axis_name(column),
        y_label: "u".into(),
        series: vec![
            Series {
                label: t!("lesson3-label-chord"),
                points: chord(&|p| p.exact_u),
                style: CHORD,
                mark: Mark::Line,
            },
            Series {
                label: t!("lesson3-label-exact-u"),
                points: along(&|p| p.exact_u),
                style: EXACT,
                mark: Mark::Dots(6),
            },
        ],
        x_marks: marks_u.clone(),
    };
    let u_over_z_chart = Chart {
        size,
        x_label: axis_name(column),
        y_label: t!("lesson3-label-u-over-z-units"),
        series: vec![
            Series {
                label: t!("lesson3-label-chord"),
                points: chord(&|p| p.exact_u / p.exact_z),
                style: CHORD,
                mark: Mark::Line,
            },
            Series {
                label: t!("lesson3-label-exact-u-over-z"),
                points: along(&|p| p.exact_u / p.exact_z),
                style: EXACT,
                mark: Mark::Dots(6),
            },
        ],
        x_marks: marks_u,
    };
    let picture = panels(
        &[
            Panel::new(z_chart.draw(), t!("lesson3-label-z-curved")),
            Panel::new(inv_chart.draw(), t!("lesson3-label-inv-z-straight")),
            Panel::new(u_chart.draw(), t!("lesson3-label-u-curved")),
            Panel::new(u_over_z_chart.draw(), t!("lesson3-label-u-over-z-straight")),
        ],
        2,
    );
    Figure::png(
        "lesson3_why.png",
        t!("lesson3-figure-why-title"),
        t!(
            "lesson3-figure-why-caption",
            z = format_number(z_bend as f32),
            inv = format_number(inv_bend as f32),
            u = format_number(u_bend as f32),
            uoverz = format_number(u_over_z_bend as f32)
        ),
        &["3.5", "3.6", "3.3", "3.2"],
        vec![
            Number::new(t!("lesson3-number-bend-z"), format_number(z_bend as f32)),
            Number::new(t!("lesson3-number-bend-inv-z"), format_number(inv_bend as f32)),
            Number::new(t!("lesson3-number-bend-u"), format_number(u_bend as f32)),
            Number::new(t!("lesson3-number-bend-u-over-z"), format_number(u_over_z_bend as f32)),
        ],
        picture,
    )
}

/// (3.6) 1/w at the NDC point (x_ndc, y_ndc) of a triangle whose clip-space corners are `clip`
/// (x, y, w each): their plane A·x + B·y + C·w = D, divided by w, is
/// A·x_ndc + B·y_ndc + C = D/w — so 1/w is affine in x_ndc and y_ndc, hence on screen.
pub fn inv_w_on_plane(clip: [DVec3; 3], x_ndc: f64, y_ndc: f64) -> f64 {
    let n = (clip[1] - clip[0]).cross(clip[2] - clip[0]);
    let d = n.dot(clip[0]);
    // (3.6) 1/w = (A·x_ndc + B·y_ndc + C) / D
    (n.x * x_ndc + n.y * y_ndc + n.z) / d
}
