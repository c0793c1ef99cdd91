//! Figure 3: the viewport mapping (1.6) on the rendered frame, with the NDC corners labelled
//! at their pixel positions, and the screen's y-up axes against the image's row-down axes.

use crate::t;
use glam::{Vec2, Vec3};

use super::plot::IMAGE_AXIS;
use super::scene::{px, Scene, BACKGROUND};
use crate::framebuffer::{to_rgb8, Framebuffer};
use crate::lesson::{Figure, Number, Picture};
use crate::overlay::{Overlay, Style};
use crate::text;
use crate::viewport::image_row;

/// Margins around the frame in output pixels: left, right, bottom, top.
const MARGINS: [u32; 4] = [170, 40, 132, 56];

/// Where the model origin lands: screen point, pixel column and image row.
pub fn model_origin_pixel(scene: &Scene) -> (Vec3, u32, i64) {
    let s = scene.follow(Vec3::ZERO, &scene.matrices).p_screen;
    (s, s.x.floor().max(0.0) as u32, image_row(s.y, scene.height))
}

/// Figure 3.
pub fn viewport_figure(scene: &Scene, fb: &Framebuffer) -> Figure {
    let (w, h) = (fb.width, fb.height);
    let zoom = (420 / w.max(h)).clamp(1, 420);
    // The frame pasted into a larger image, so the axes and labels fit around it.
    let m = MARGINS.map(|o| o.div_ceil(zoom));
    let (pw, ph) = (w + m[0] + m[1], h + m[2] + m[3]);
    let mut padded = image::RgbImage::from_pixel(pw, ph, image::Rgb(to_rgb8(BACKGROUND * 0.6)));
    image::imageops::replace(&mut padded, &fb.to_image(), m[0] as i64, m[3] as i64);
    let mut o = Overlay::from_image(&padded, zoom);
    // Frame screen coordinates → padded screen coordinates (both y up).
    let shift = Vec2::new(m[0] as f32, m[2] as f32);
    let at = |p: Vec2| p + shift;
    let (wf, hf) = (w as f32, h as f32);
    let z = zoom as f32;
    let white = [255, 255, 255, 255];
    let border = Style::solid([150, 150, 160, 255], 1.0);
    o.polygon(
        &[at(Vec2::ZERO), at(Vec2::new(wf, 0.0)), at(Vec2::new(wf, hf)), at(Vec2::new(0.0, hf))],
        border,
        None,
    );

    // The screen's axes, just outside the bottom and left edges: x right, y up.
    let gap = 10.0 / z;
    o.arrow(at(Vec2::new(0.0, -gap)), at(Vec2::new(wf * 0.98, -gap)), Style::AXIS_X);
    o.arrow(at(Vec2::new(-gap, 0.0)), at(Vec2::new(-gap, hf * 0.98)), Style::AXIS_Y);
    let put = |o: &mut Overlay, p: Vec2, (dx, dy): (f32, f32), s: &str, rgba: [u8; 4]| {
        let (x, y) = o.to_canvas(p);
        o.text_box(x + dx, y + dy, s, rgba);
    };
    put(&mut o, at(Vec2::new(wf * 0.5, -gap)), (-60.0, 8.0), &t!("lesson1-viewport-1"), Style::AXIS_X.rgba);
    put(
        &mut o,
        at(Vec2::new(-gap, hf * 0.2)),
        (-118.0, -24.0),
        &t!("lesson1-viewport-2"),
        Style::AXIS_Y.rgba,
    );
    put(&mut o, at(Vec2::new(-gap, hf * 0.2)), (-118.0, -4.0), &t!("lesson1-viewport-3"), Style::AXIS_Y.rgba);
    put(
        &mut o,
        at(Vec2::new(-gap, hf * 0.2)),
        (-118.0, 14.0),
        &t!("lesson1-viewport-3b"),
        Style::AXIS_Y.rgba,
    );
    // The image's axes from the top-left corner: column right, row down.
    let gap2 = 30.0 / z;
    o.arrow(at(Vec2::new(0.0, hf + gap)), at(Vec2::new(wf * 0.6, hf + gap)), IMAGE_AXIS);
    o.arrow(at(Vec2::new(-gap2, hf)), at(Vec2::new(-gap2, hf * 0.45)), IMAGE_AXIS);
    put(&mut o, at(Vec2::new(wf * 0.6, hf + gap)), (8.0, -12.0), &t!("lesson1-viewport-4"), IMAGE_AXIS.rgba);
    put(&mut o, at(Vec2::new(-gap2, hf * 0.45)), (-140.0, 4.0), &t!("lesson1-viewport-5"), IMAGE_AXIS.rgba);
    put(&mut o, at(Vec2::new(-gap2, hf * 0.45)), (-140.0, 22.0), &t!("lesson1-viewport-6"), IMAGE_AXIS.rgba);

    // The NDC corners and origin at their pixel positions (1.6).
    let vp = scene.screen_from_ndc();
    let corners = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0), (0.0, 0.0)];
    for (k, (x, y)) in corners.into_iter().enumerate() {
        let p = vp.transform_point3(Vec3::new(x, y, 0.0)).truncate();
        o.point(at(p), 4.0, Style::MARK);
        let s = format!("({}, {}) → ({}, {})", ndc(x), ndc(y), p.x, p.y);
        let (tw, th) = text::measure(&s, o.text_size);
        let (dx, dy) = match k {
            0 => (8.0, -th - 10.0),
            1 => (-tw - 8.0, -th - 10.0),
            2 => (-tw - 8.0, 10.0),
            3 => (8.0, 10.0),
            _ => (8.0, 8.0),
        };
        put(&mut o, at(p), (dx, dy), &s, white);
    }

    // The vertex highest on screen and its image row: high y, small row.
    let s = scene
        .follow_all(&scene.matrices)
        .iter()
        .map(|s| s.p_screen)
        .fold(Vec3::splat(f32::NEG_INFINITY), |a, p| if p.y > a.y { p } else { a });
    let (col, row) = (s.x.floor() as i64, image_row(s.y, h));
    o.ring(at(s.truncate()), 6.0, Style::EDGE);
    put(&mut o, at(s.truncate()), (10.0, -30.0), &t!("lesson1-viewport-7"), Style::EDGE.rgba);
    // Its height counted both ways: y from the bottom on the green axis, the row from the top
    // on the pink one.
    let guide = Style { rgba: [255, 220, 60, 200], width: 1.0, dashed: true };
    o.segment(at(s.truncate()), at(Vec2::new(-gap2, s.y)), guide);
    put(
        &mut o,
        at(Vec2::new(0.0, s.y)),
        (6.0, -22.0),
        &t!("lesson1-viewport-8", v1 = px(s.y)),
        Style::AXIS_Y.rgba,
    );
    let row_text = t!("lesson1-viewport-9", row = row);
    let tw = text::measure(&row_text, o.text_size).0;
    put(&mut o, at(Vec2::new(-gap2, s.y)), (-tw - 8.0, 4.0), &row_text, IMAGE_AXIS.rgba);
    let bottom = at(Vec2::new(0.0, 0.0));
    let lines = [
        t!("lesson1-viewport-10"),
        t!("lesson1-viewport-11"),
        t!("lesson1-viewport-12", v1 = px(s.x), v2 = px(s.y), col = col, h = h, v5 = s.y.floor(), row = row),
        t!("lesson1-viewport-13"),
    ];
    for (k, line) in lines.iter().enumerate() {
        put(&mut o, bottom, (0.0, 36.0 + 22.0 * k as f32), line, white);
    }
    Figure {
        file: "lesson1_viewport.png".into(),
        title: t!("lesson1-viewport-14"),
        caption: t!("lesson1-viewport-15", w = w, h = h),
        tags: vec!["1.6"],
        numbers: vec![
            Number::new(t!("lesson1-viewport-16"), "(0, 0)"),
            Number::new(t!("lesson1-viewport-17"), format!("({w}, {h})")),
            Number::new(t!("lesson1-viewport-18"), format!("({}, {})", px(s.x), px(s.y))),
            Number::new(t!("lesson1-viewport-19"), format!("({col}, {row})")),
        ],
        picture: Picture::Png(o.into_image()),
    }
}

fn ndc(v: f32) -> &'static str {
    match v as i32 {
        -1 => "−1",
        1 => "1",
        _ => "0",
    }
}
