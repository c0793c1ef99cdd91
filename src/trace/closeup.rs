//! The annotated close-up of a traced pixel: the rendered frame around it, enlarged, with the
//! candidate triangles' outlines, the pixel and its centre, and the shading vectors drawn as
//! labelled arrows from the centre; the numbers in a panel beside it.

use glam::Vec2;

use super::report::number;
use super::Trace;
use crate::figure::{panels, Panel, BACKGROUND};
use crate::overlay::{Overlay, Style};
use crate::raster::{pixel_centre, PixelRect};
use crate::t;
use crate::text;

/// Pixels shown on each side of the traced one.
const RADIUS: u32 = 9;
/// Output pixels per frame pixel.
const ZOOM: u32 = 26;
/// The length, in frame pixels, of a unit vector lying in the image plane.
const ARROW: f32 = 7.0;
/// Label text size.
const LABEL: f32 = 17.0;

/// The winning triangle's outline.
const WINNER: Style = Style::solid([255, 255, 255, 230], 2.5);
/// A candidate that covers the pixel but lost the depth test.
const LOSER: Style = Style::solid([170, 170, 170, 220], 2.0);
/// A candidate whose box holds the pixel but which does not cover it.
const MISS: Style = Style { rgba: [170, 170, 170, 200], width: 1.5, dashed: true };

/// The style of a shading vector's arrow, by its label.
fn arrow_style(label: &str) -> Style {
    match label {
        "n" => Style::NORMAL,
        "n′" => Style::solid([190, 150, 255, 255], 2.5),
        "v" => Style::VIEW,
        "t" => Style::AXIS_X,
        "b" => Style::solid([255, 150, 50, 255], 2.5),
        l if l.starts_with('l') => Style::LIGHT,
        _ => Style::HALF,
    }
}

/// A canvas rectangle (x, y, width, height).
type Boxed = (f32, f32, f32, f32);

fn overlaps(a: Boxed, b: Boxed) -> bool {
    a.0 < b.0 + b.2 && b.0 < a.0 + a.2 && a.1 < b.1 + b.3 && b.1 < a.1 + a.3
}

fn holds(b: Boxed, p: Vec2) -> bool {
    p.x >= b.0 && p.x <= b.0 + b.2 && p.y >= b.1 && p.y <= b.1 + b.3
}

/// Whether the box `b` covers part of a segment.
fn crosses(b: Boxed, lines: &[(Vec2, Vec2)]) -> bool {
    lines.iter().any(|(a, z)| {
        let steps = (a.distance(*z) / 3.0).ceil().max(1.0) as u32;
        (0..=steps).any(|k| holds(b, a.lerp(*z, k as f32 / steps as f32)))
    })
}

/// Where a label of size `(tw, th)` goes beyond the tip of its arrow: the first spot, turning
/// away from the arrow's direction bit by bit, that stays on the canvas and covers no other
/// label, no arrow and not the pixel centre — and, if such a spot exists, no triangle edge.
fn place(
    tip: Vec2,
    dir: Vec2,
    (tw, th): (f32, f32),
    canvas: (f32, f32),
    taken: &[Boxed],
    arrows: &[(Vec2, Vec2)],
    edges: &[(Vec2, Vec2)],
) -> Boxed {
    let dir = dir.try_normalize().unwrap_or(Vec2::new(0.7, 0.7));
    let pad = 5.0;
    let size = (tw + 2.0 * pad, th + 2.0 * pad);
    let mut spots = Vec::new();
    for reach in [1.0f32, 1.8, 2.6] {
        for turn in [0.0f32, 30.0, -30.0, 60.0, -60.0, 90.0, -90.0, 135.0, -135.0, 180.0] {
            let d = Vec2::from_angle(turn.to_radians()).rotate(dir);
            let centre = tip + d * (reach * 0.5 * size.0.max(size.1) + 8.0);
            spots.push((centre.x - size.0 / 2.0, centre.y - size.1 / 2.0, size.0, size.1));
        }
    }
    let fits = |b: Boxed| {
        let on_canvas = b.0 >= 0.0 && b.1 >= 0.0 && b.0 + b.2 <= canvas.0 && b.1 + b.3 <= canvas.1;
        on_canvas && !taken.iter().any(|t| overlaps(*t, b)) && !crosses(b, arrows)
    };
    let best = spots.iter().find(|b| fits(**b) && !crosses(**b, edges));
    *best.or_else(|| spots.iter().find(|b| fits(**b))).unwrap_or(&spots[0])
}

/// The numbers beside the picture, one line each, in the colour of what they describe.
fn legend(trace: &Trace) -> image::RgbaImage {
    let g = &trace.geometry;
    let white = [235, 235, 235, 255];
    let mut lines: Vec<(String, [u8; 4])> = vec![
        (
            t!("closeup-pixel", x = trace.pixel.0, y = trace.pixel.1, w = trace.size.0, h = trace.size.1),
            white,
        ),
        (t!("closeup-screen-pixel", x = g.screen_pixel.0, y = g.screen_pixel.1), white),
    ];
    match g.winner {
        Some(k) => lines.push((t!("closeup-winner", triangle = k), white)),
        None => lines.push((t!("closeup-no-winner"), white)),
    }
    for (k, _, covered) in &g.candidates {
        if Some(*k) != g.winner {
            let line =
                if *covered { t!("closeup-loser", triangle = k) } else { t!("closeup-miss", triangle = k) };
            lines.push((line, [190, 190, 190, 255]));
        }
    }
    let [r, gr, b] = trace.colour;
    let l = trace.linear;
    lines.push((
        t!(
            "closeup-colour",
            linear = format!("({}, {}, {})", number(l.x), number(l.y), number(l.z)),
            rgb = format!("({r}, {gr}, {b})")
        ),
        white,
    ));
    if !g.arrows.is_empty() {
        lines.push((t!("closeup-arrows", px = ARROW), white));
    }
    for a in &g.arrows {
        let d = a.dir;
        let text = format!("{:<2} = ({}, {}, {})", a.label, number(d.x), number(d.y), number(d.z));
        lines.push((text, arrow_style(a.label).rgba));
    }
    let size = 15.0;
    let line_h = text::measure("Ag", size).1 + 9.0;
    let width = lines.iter().map(|(t, _)| text::measure(t, size).0).fold(0.0, f32::max) + 24.0;
    let height = line_h * lines.len() as f32 + 16.0;
    let mut o = Overlay::blank(width.ceil() as u32, height.ceil() as u32, BACKGROUND, 1.0);
    o.text_size = size;
    for (k, (t, rgba)) in lines.iter().enumerate() {
        o.text_box(10.0, 8.0 + k as f32 * line_h, t, *rgba);
    }
    o.into_image()
}

/// The close-up of `trace`'s pixel on `frame`, the image `tutor render` writes with the same
/// flags: 19×19 pixels around it (fewer at a small frame's edge) at 26×, the candidates'
/// outlines, the pixel, and n, l, v, h (t, b, n′ for bump and displacement) as arrows from
/// the centre, each labelled in its colour; the numbers in a panel on the right.
pub fn closeup(trace: &Trace, frame: &image::RgbImage) -> image::RgbaImage {
    let (w, h) = (frame.width(), frame.height());
    let (x, j) = trace.geometry.screen_pixel;
    let (side_x, side_y) = ((2 * RADIUS + 1).min(w), (2 * RADIUS + 1).min(h));
    let x0 = x.saturating_sub(RADIUS).min(w - side_x);
    let y0 = j.saturating_sub(RADIUS).min(h - side_y);
    let region = PixelRect { x0, y0, x1: x0 + side_x - 1, y1: y0 + side_y - 1 };
    let mut o = Overlay::zoomed(frame, region, ZOOM);
    o.pixel_grid(Style::GRID);
    let g = &trace.geometry;
    // The losers under the winner, so the winner's outline is the one on top.
    let mut order: Vec<_> = g.candidates.iter().collect();
    order.sort_by_key(|(t, _, covered)| (Some(*t) == g.winner, *covered));
    for (t, points, covered) in order {
        let style = if Some(*t) == g.winner {
            WINNER
        } else if *covered {
            LOSER
        } else {
            MISS
        };
        o.polygon(points, style, None);
    }
    let pixel = PixelRect { x0: x, y0: j, x1: x, y1: j };
    o.pixel_rect(pixel, Style::solid([0, 0, 0, 255], 4.0));
    o.pixel_rect(pixel, Style::solid([255, 255, 255, 255], 1.5));
    let c = pixel_centre(x, j);
    let canvas_of = |o: &Overlay, p: Vec2| Vec2::from(o.to_canvas(p));
    let centre = canvas_of(&o, c);
    let tips: Vec<Vec2> = g.arrows.iter().map(|a| c + Vec2::new(a.dir.x, a.dir.y) * ARROW).collect();
    for (a, tip) in g.arrows.iter().zip(&tips) {
        o.arrow(c, *tip, arrow_style(a.label));
    }
    o.point(c, 4.5, Style::solid([0, 0, 0, 255], 1.0));
    o.point(c, 3.0, Style::solid([255, 255, 255, 255], 1.0));
    let lines: Vec<(Vec2, Vec2)> = tips.iter().map(|t| (centre, canvas_of(&o, *t))).collect();
    let edges: Vec<(Vec2, Vec2)> = g
        .candidates
        .iter()
        .flat_map(|(_, p, _)| [(p[0], p[1]), (p[1], p[2]), (p[2], p[0])])
        .map(|(a, b)| (canvas_of(&o, a), canvas_of(&o, b)))
        .collect();
    let (cw, ch) = o.size();
    // The centre is taken too, so no label sits on it.
    let mut taken: Vec<Boxed> = vec![(centre.x - 12.0, centre.y - 12.0, 24.0, 24.0)];
    o.text_size = LABEL;
    for (k, a) in g.arrows.iter().enumerate() {
        let tip = lines[k].1;
        let measured = text::measure(a.label, LABEL);
        let others: Vec<_> = lines.iter().enumerate().filter(|(i, _)| *i != k).map(|(_, l)| *l).collect();
        let b = place(tip, tip - centre, measured, (cw as f32, ch as f32), &taken, &others, &edges);
        taken.push(b);
        o.text_box(b.0 + 5.0, b.1 + 5.0, a.label, arrow_style(a.label).rgba);
    }
    let caption = t!(
        "closeup-caption",
        shader = trace.shader.name(),
        x = trace.pixel.0,
        y = trace.pixel.1,
        w = side_x,
        h = side_y,
        zoom = ZOOM
    );
    panels(&[Panel::new(o.into_image(), caption), Panel::new(legend(trace), t!("closeup-numbers"))], 2)
}
