//! The lesson's pictures of the height map, its differences, the normals and the shading,
//! each built from the samples of one render (see `scene.rs`); the pictures that compare the
//! two tangent frames are in `frames.rs`.

use crate::t;
use glam::{Vec2, Vec3};

use crate::figure::{format_number, heatmap, panels, with_colorbar, Panel, BACKGROUND};
use crate::framebuffer::to_rgb8;
use crate::lesson::{Figure, Number};
use crate::overlay::{Anchor, Overlay, Style};
use crate::raster::PixelRect;
use crate::tangent::height;
use crate::texture::Texture;

use super::scene::{angle_degrees, normal_image, shade, NormalShown, Sample, Samples, TangentFrame};
use crate::games101::COURSE;

/// The background colour of renders, as a linear colour.
pub fn background() -> Vec3 {
    Vec3::from(BACKGROUND.map(|c| c as f32 / 255.0))
}

/// `(x, y, z)` with 3 decimals.
pub fn v3(v: Vec3) -> String {
    format!("({:.3}, {:.3}, {:.3})", v.x, v.y, v.z)
}

pub(super) fn rgb(img: &image::RgbaImage) -> image::RgbImage {
    image::RgbImage::from_fn(img.width(), img.height(), |x, y| {
        let p = img.get_pixel(x, y).0;
        image::Rgb([p[0], p[1], p[2]])
    })
}

pub(super) fn dimmed(img: &image::RgbImage, k: f32) -> image::RgbImage {
    image::RgbImage::from_fn(img.width(), img.height(), |x, y| {
        image::Rgb(img.get_pixel(x, y).0.map(|c| (c as f32 * k).round() as u8))
    })
}

/// The texel (column, row; row 0 at the top) holding `uv`.
fn texel_of(map: &Texture, uv: Vec2) -> (i64, i64) {
    map.texel_index(uv)
}

/// The uv of the centre of texel (column i, row j).
fn texel_centre(map: &Texture, i: i64, j: i64) -> Vec2 {
    Vec2::new((i as f32 + 0.5) / map.width as f32, 1.0 - (j as f32 + 0.5) / map.height as f32)
}

/// The range of h over every texel.
pub fn height_range(map: &Texture) -> (f32, f32) {
    map.texels
        .iter()
        .map(|t| t.truncate().length() * 255.0)
        .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), h| (lo.min(h), hi.max(h)))
}

/// (a) The height map and the two differences the shader takes of it, each with a colour bar.
pub fn height_map_figure(map: &Texture, probe_uv: Option<Vec2>) -> Figure {
    let side = 360.0_f32;
    let k = (side / map.width.max(map.height) as f32).min(1.0);
    let (dw, dh) =
        (((map.width as f32 * k).round() as u32).max(1), ((map.height as f32 * k).round() as u32).max(1));
    // The texel that display pixel (x, y), y up, shows: nearest, row 0 of the map at the top.
    let texel = |x: u32, y: u32| {
        let i = ((x as f32 + 0.5) / k) as i64;
        let j = (((dh - 1 - y) as f32 + 0.5) / k) as i64;
        texel_centre(map, i.min(map.width as i64 - 1), j.min(map.height as i64 - 1))
    };
    let (lo, hi) = height_range(map);
    let slopes: Vec<(f32, f32)> = (0..dw * dh)
        .map(|i| crate::tangent::height_differences(map, texel(i % dw, i / dw), COURSE.kh, COURSE.kn))
        .collect();
    let m = slopes.iter().fold(0.0_f32, |m, d| m.max(d.0.abs()).max(d.1.abs())).max(1e-6);
    let mark = |img: image::RgbImage| {
        let mut o = Overlay::from_image(&img, 1);
        if let Some(uv) = probe_uv {
            let p = Vec2::new(uv.x.clamp(0.0, 1.0) * dw as f32, uv.y.clamp(0.0, 1.0) * dh as f32);
            o.ring(p, 7.0, Style::MARK);
        }
        rgb(&o.into_image())
    };
    let h_img = mark(heatmap(dw, dh, (lo, hi), |x, y| Some(height(map, texel(x, y)))));
    let du_img = mark(heatmap(dw, dh, (-m, m), |x, y| Some(slopes[(y * dw + x) as usize].0)));
    let dv_img = mark(heatmap(dw, dh, (-m, m), |x, y| Some(slopes[(y * dw + x) as usize].1)));
    let img = panels(
        &[
            Panel::new(
                with_colorbar(&h_img, (lo, hi), &t!("lesson6-figures-height-map-figure-1")),
                t!("lesson6-figures-height-map-figure-2"),
            ),
            Panel::new(with_colorbar(&du_img, (-m, m), "dU"), t!("lesson6-figures-height-map-figure-3")),
            Panel::new(with_colorbar(&dv_img, (-m, m), "dV"), t!("lesson6-figures-height-map-figure-4")),
        ],
        3,
    );
    let caption = t!(
        "lesson6-figures-height-map-figure-5",
        width = map.width,
        height = map.height,
        dw = dw,
        dh = dh,
        v5 = format_number(COURSE.kh * COURSE.kn)
    );
    let numbers = vec![
        Number::new(
            t!("lesson6-label-size"),
            t!("lesson6-figures-height-map-figure-6", width = map.width, height = map.height),
        ),
        Number::new(
            t!("lesson6-figures-height-map-figure-7"),
            format!("{} … {}", format_number(lo), format_number(hi)),
        ),
        Number::new(
            t!("lesson6-figures-height-map-figure-8"),
            format!("{}, {}, {}", COURSE.kh, COURSE.kn, format_number(COURSE.kh * COURSE.kn)),
        ),
        Number::new(t!("lesson6-figures-height-map-figure-9"), format_number(m)),
    ];
    Figure::png(
        "lesson6_height_map.png",
        t!("lesson6-figures-height-map-figure-10"),
        caption,
        &["6.1", "6.2"],
        numbers,
        img,
    )
}

/// The three heights the probe's dU and dV come from, on the texels themselves.
pub fn differences_figure(map: &Texture, probe: &Sample) -> Figure {
    let (i, j) = texel_of(map, probe.uv);
    let half = 5i64;
    let (w, h) = (map.width as i64, map.height as i64);
    let x0 = (i - half).clamp(0, (w - 1 - 2 * half).max(0));
    let row0 = (j - half).clamp(0, (h - 1 - 2 * half).max(0));
    let (x1, row1) = ((x0 + 2 * half).min(w - 1), (row0 + 2 * half).min(h - 1));
    // Screen rows count from the bottom: texel row r is screen row h − 1 − r.
    let region =
        PixelRect { x0: x0 as u32, y0: (h - 1 - row1) as u32, x1: x1 as u32, y1: (h - 1 - row0) as u32 };
    let grey = image::RgbImage::from_fn(map.width, map.height, |x, y| {
        let t = map.texel(x as i64, y as i64);
        image::Rgb(to_rgb8(t.truncate()))
    });
    let zoom = 34;
    let mut o = Overlay::zoomed(&grey, region, zoom);
    o.pixel_grid(Style::GRID);
    let centre = |ci: i64, cj: i64| Vec2::new(ci as f32 + 0.5, (h - 1 - cj) as f32 + 0.5);
    let h0 = height(map, probe.uv);
    let h_u = height(map, probe.uv + Vec2::new(1.0 / map.width as f32, 0.0));
    let h_v = height(map, probe.uv + Vec2::new(0.0, 1.0 / map.height as f32));
    let (iu, ju) = texel_of(map, probe.uv + Vec2::new(1.0 / map.width as f32, 0.0));
    let (iv, jv) = texel_of(map, probe.uv + Vec2::new(0.0, 1.0 / map.height as f32));
    let square = |o: &mut Overlay, ci: i64, cj: i64, style: Style| {
        let r = PixelRect { x0: ci as u32, y0: (h - 1 - cj) as u32, x1: ci as u32, y1: (h - 1 - cj) as u32 };
        o.pixel_rect(r, style.with_width(3.0));
    };
    let here = Style::solid([255, 220, 60, 255], 3.0);
    let along_u = Style::solid([240, 70, 70, 255], 3.0);
    let along_v = Style::solid([70, 220, 90, 255], 3.0);
    square(&mut o, iu, ju, along_u);
    square(&mut o, iv, jv, along_v);
    square(&mut o, i, j, here);
    if (iu, ju) != (i, j) {
        o.arrow(centre(i, j), centre(iu, ju), along_u);
    }
    if (iv, jv) != (i, j) {
        o.arrow(centre(i, j), centre(iv, jv), along_v);
    }
    o.text_size = 15.0;
    // Each label beside its own square: h(u, v) to the left, the step along u below-right,
    // the step along v above-right.
    o.label(centre(i, j) - Vec2::new(0.5, 0.0), &format!("h(u, v) = {h0:.3}"), Anchor::AboveLeft);
    o.label(centre(iu, ju) + Vec2::new(0.5, -0.5), &format!("h(u + 1/W, v) = {h_u:.3}"), Anchor::BelowRight);
    o.label(centre(iv, jv) + Vec2::new(0.5, 0.5), &format!("h(u, v + 1/H) = {h_v:.3}"), Anchor::AboveRight);
    let (d_u, d_v) = probe.slopes(map);
    let (cw, ch) = o.size();
    let lines = [
        // U+2212 for the minus sign, as in the formulas.
        t!(
            "lesson6-figures-differences-figure-1",
            v1 = format_number(COURSE.kh * COURSE.kn),
            h_u = format!("{:.3}", h_u),
            h0 = format!("{:.3}", h0),
            v4 = format!("{d_u:.4}").replace('-', "−")
        ),
        t!(
            "lesson6-figures-differences-figure-2",
            v1 = format_number(COURSE.kh * COURSE.kn),
            h_v = format!("{:.3}", h_v),
            h0 = format!("{:.3}", h0),
            v4 = format!("{d_v:.4}").replace('-', "−")
        ),
    ];
    let _ = cw;
    o.text_box(6.0, 6.0, &t!("lesson6-figures-differences-figure-3"), [255, 255, 255, 255]);
    o.text_box(6.0, ch as f32 - 52.0, &lines[0], [255, 255, 255, 255]);
    o.text_box(6.0, ch as f32 - 26.0, &lines[1], [255, 255, 255, 255]);
    let caption = t!(
        "lesson6-figures-differences-figure-4",
        x = format!("{:.4}", probe.uv.x),
        y = format!("{:.4}", probe.uv.y),
        width = map.width,
        height = map.height
    );
    let numbers = vec![
        Number::new(
            t!("lesson6-figures-differences-figure-5"),
            t!("lesson6-figures-differences-figure-6", i = i, j = j),
        ),
        Number::new("h(u, v), h(u + 1/W, v), h(u, v + 1/H)", format!("{h0:.3}, {h_u:.3}, {h_v:.3}")),
        Number::new(t!("lesson6-figures-differences-figure-7"), format!("{d_u:.4}, {d_v:.4}")),
    ];
    Figure::png(
        "lesson6_differences.png",
        t!("lesson6-figures-differences-figure-8"),
        caption,
        &["6.1", "6.2"],
        numbers,
        o.into_image(),
    )
}

/// (b) The normals as colours: unperturbed and bumped in both frames.
pub fn normals_figure(samples: &Samples, map: &Texture, probe: Option<(u32, u32)>) -> Figure {
    let bg = background();
    let ring = |img: image::RgbImage| {
        let mut o = Overlay::from_image(&img, 1);
        if let Some((x, y)) = probe {
            o.ring(Vec2::new(x as f32 + 0.5, y as f32 + 0.5), 8.0, Style::solid([255, 255, 255, 255], 2.0));
        }
        o.into_image()
    };
    let shown = [
        (NormalShown::Unperturbed, t!("lesson6-figures-normals-figure-1")),
        (NormalShown::Bumped(TangentFrame::Course), t!("lesson6-figures-normals-figure-2")),
        (NormalShown::Bumped(TangentFrame::UvDerivatives), t!("lesson6-figures-normals-figure-3")),
    ];
    let mut list: Vec<Panel> =
        shown.iter().map(|(s, c)| Panel::new(ring(normal_image(samples, map, *s, bg)), c.clone())).collect();
    // The colouring's legend, in the first panel's top-left corner (the sphere leaves it empty).
    {
        let mut o = Overlay::from_image(&image::DynamicImage::ImageRgba8(list[0].image.clone()).to_rgb8(), 1);
        o.text_size = 13.0;
        o.legend(&[
            &t!("lesson6-figures-normals-figure-4"),
            &t!("lesson6-figures-normals-figure-5"),
            &t!("lesson6-figures-normals-figure-6"),
        ]);
        list[0].image = o.into_image();
    }
    let changed = samples
        .iter()
        .filter(|(_, _, s)| angle_degrees(s.bumped_normal(map, TangentFrame::UvDerivatives), s.n) > 5.0)
        .count();
    let caption = t!("lesson6-figures-normals-figure-7");
    let numbers = vec![
        Number::new(t!("lesson6-figures-normals-figure-8"), samples.covered()),
        Number::new(t!("lesson6-figures-normals-figure-9"), changed),
    ];
    Figure::png(
        "lesson6_normals.png",
        t!("lesson6-figures-normals-figure-10"),
        caption,
        &["6.3", "6.4", "6.7"],
        numbers,
        panels(&list, 3),
    )
}

/// (e) Blinn-Phong with the plain and the bumped normals.
pub fn shading_figure(samples: &Samples, map: &Texture, texture: Option<&Texture>) -> Figure {
    let bg = background();
    let img = |shown: NormalShown| {
        let image = samples.image(bg, |s| shade(s, super::scene::normal_of(s, map, shown), texture));
        image::DynamicImage::ImageRgb8(image).to_rgba8()
    };
    let list = [
        Panel::new(img(NormalShown::Unperturbed), t!("lesson6-figures-shading-figure-1")),
        Panel::new(img(NormalShown::Bumped(TangentFrame::Course)), t!("lesson6-figures-shading-figure-2")),
        Panel::new(
            img(NormalShown::Bumped(TangentFrame::UvDerivatives)),
            t!("lesson6-figures-shading-figure-3"),
        ),
    ];
    let kd = if texture.is_some() {
        t!("lesson6-figures-shading-figure-4")
    } else {
        t!("lesson6-figures-shading-figure-5")
    };
    let caption = t!("lesson6-figures-shading-figure-6", kd = kd);
    let numbers = vec![
        Number::new(
            t!("lesson6-figures-shading-figure-7"),
            t!(
                "lesson6-figures-shading-figure-8",
                v1 = v3(COURSE.lights[0].position),
                v2 = v3(COURSE.lights[1].position),
                v3 = COURSE.lights[0].intensity.x
            ),
        ),
        Number::new(
            t!("lesson6-figures-shading-figure-9"),
            format!("{}, {}, {}", COURSE.material.ka.x, COURSE.material.ks.x, COURSE.material.p),
        ),
    ];
    Figure::png(
        "lesson6_shading.png",
        t!("lesson6-figures-shading-figure-10"),
        caption,
        &["6.3", "6.4", "6.7"],
        numbers,
        panels(&list, 3),
    )
}
