//! Figure 6, minification: a checker plane receding to the horizon, read by nearest, bilinear
//! and trilinear mipmapping (`tutor::mipmap`), and the level D each pixel chose.
//!
//! The draw keeps each pixel's perspective-correct uv (the shared rasterizer, as every render
//! of the lesson); the texture pass after it takes the uv derivatives from neighbouring
//! pixels, which one pixel's shader cannot see.

use crate::t;
use glam::{Mat4, Vec2, Vec3, Vec4};

use super::scene::{self, Look, Lookup};
use crate::figure::{format_number, heatmap, panels, with_colorbar, Panel};
use crate::lesson::{Figure, Number, Picture};
use crate::mesh::Mesh;
use crate::mipmap::{Minify, MipSample, Mipmap};
use crate::overlay::{Overlay, Style};
use crate::pipeline::{Camera, Matrices};
use crate::raster::PixelMap;
use crate::texture::{Filter, Texture};

/// Texels on a side of the checker texture.
pub const CHECKER_TEXELS: u32 = 1024;
/// Texels on a side of one check: a power of two, so level 2 has one-texel checks and level 3
/// is a uniform grey.
pub const CHECK_TEXELS: u32 = 4;
/// The two colours of the checker; their mean is 0.5.
pub const DARK: f32 = 0.15;
/// The light check.
pub const LIGHT: f32 = 0.85;
/// Half the side of the square ground plane, in world units; its near edge is at z = +4.
pub const HALF_SIDE: f32 = 60.0;
/// The size of each panel.
pub const PANEL: (u32, u32) = (400, 300);

/// The checker texture: CHECKER_TEXELS² texels, checks of CHECK_TEXELS.
pub fn checker() -> Texture {
    scene::texture_from_fn(CHECKER_TEXELS, CHECKER_TEXELS, |i, j| {
        let dark = ((i / CHECK_TEXELS) + (j / CHECK_TEXELS)) % 2 == 0;
        Vec3::splat(if dark { DARK } else { LIGHT })
    })
}

/// The ground plane y = 0, x ∈ [−60, 60], z ∈ [4 − 120, 4], uv (0, 0) at its near left corner
/// and (1, 1) at its far right one.
pub fn ground() -> Mesh {
    let (near, far) = (4.0, 4.0 - 2.0 * HALF_SIDE);
    let positions = vec![
        Vec3::new(-HALF_SIDE, 0.0, near),
        Vec3::new(HALF_SIDE, 0.0, near),
        Vec3::new(HALF_SIDE, 0.0, far),
        Vec3::new(-HALF_SIDE, 0.0, far),
    ];
    Mesh {
        path: t!("lesson5-minify-ground-1").into(),
        positions,
        normals: vec![Vec3::Y; 4],
        uvs: Some(vec![Vec2::new(0.0, 0.0), Vec2::new(1.0, 0.0), Vec2::new(1.0, 1.0), Vec2::new(0.0, 1.0)]),
        triangles: vec![[0, 1, 2], [0, 2, 3]],
        normals_computed: false,
    }
}

/// The camera: 3 above the plane, looking down the plane so that the horizon is near the top of
/// the image; the far plane beyond the plane's end.
pub fn camera() -> Camera {
    Camera {
        eye: Vec3::new(0.0, 3.0, 4.0),
        target: Vec3::new(0.0, 0.1, -6.0),
        up: Vec3::Y,
        fov_y: 45.0,
        near: 0.1,
        far: 200.0,
    }
}

/// The matrices of the ground view for an image of `size`.
pub fn matrices(size: (u32, u32)) -> Matrices {
    Matrices::new(Mat4::IDENTITY, &camera(), size.0 as f32 / size.1 as f32)
}

/// The plane drawn by the shared rasterizer, keeping every pixel's perspective-correct uv.
pub fn ground_uv(size: (u32, u32)) -> PixelMap<Vec2> {
    let texture = Texture { width: 1, height: 1, texels: vec![Vec4::ONE] };
    scene::render(
        &ground(),
        &matrices(size),
        size,
        &texture,
        Look::TextureOnly,
        Lookup::Shared(Filter::Nearest),
    )
    .uv
}

/// The exact uv where the view ray through screen point `p` (pixels, y up) meets the plane,
/// by ray casting: for the checks.
pub fn ray_cast_uv(p: Vec2, size: (u32, u32)) -> Option<Vec2> {
    let m = matrices(size);
    let world_from_clip = (m.clip_from_view * m.view_from_world).inverse();
    let ndc = Vec2::new(2.0 * p.x / size.0 as f32 - 1.0, 2.0 * p.y / size.1 as f32 - 1.0);
    let a = world_from_clip.project_point3(ndc.extend(-1.0));
    let b = world_from_clip.project_point3(ndc.extend(1.0));
    let t = a.y / (a.y - b.y);
    if !(0.0..=1.0).contains(&t) {
        return None;
    }
    let hit = a + (b - a) * t;
    Some(Vec2::new((hit.x + HALF_SIDE) / (2.0 * HALF_SIDE), (4.0 - hit.z) / (2.0 * HALF_SIDE)))
}

/// What the figure measured, for its caption and the checks.
#[derive(Clone, Debug)]
pub struct Minified {
    /// The three filters' texture passes, in the order of [`Minify`].
    pub passes: [PixelMap<MipSample>; 3],
    /// The number of mip levels.
    pub levels: usize,
}

/// The three texture passes over the ground at `size`.
pub fn minified(size: (u32, u32)) -> Minified {
    let mip = Mipmap::new(&checker());
    let uv = ground_uv(size);
    let passes = [Minify::Nearest, Minify::Bilinear, Minify::Trilinear].map(|f| mip.texture_pass(&uv, f));
    Minified { passes, levels: mip.levels.len() }
}

/// Mean |c − 0.5| over the pixels whose level D is at least `from`, and their count.
pub fn mean_contrast(pass: &PixelMap<MipSample>, from: f32) -> (f32, usize) {
    let far: Vec<f32> = pass.values().filter(|s| s.level >= from).map(|s| (s.colour.x - 0.5).abs()).collect();
    (far.iter().sum::<f32>() / far.len().max(1) as f32, far.len())
}

/// The lowest screen row (y up) of the centre column whose level D is at least `from`.
fn band_edge(pass: &PixelMap<MipSample>, from: f32) -> Option<u32> {
    let x = pass.width() / 2;
    (0..pass.height()).find(|&y| pass.at(x, y).is_some_and(|s| s.level >= from))
}

/// The level from which a pixel's footprint spans two checks, 2·CHECK_TEXELS texels: there the
/// mipmap level is a uniform 0.5, and any single texel is light or dark.
pub fn grey_level() -> f32 {
    (2.0 * CHECK_TEXELS as f32).log2()
}

/// Output pixels per rendered pixel in the close-ups of the far band.
const CLOSEUP_ZOOM: u32 = 4;

/// A close-up of `img` (screen rows `y0 .. y0 + rows`, columns `x0 .. x0 + cols`), enlarged.
fn closeup(img: &image::RgbImage, x0: u32, y0: u32, cols: u32, rows: u32) -> image::RgbaImage {
    let h = img.height();
    // Screen rows are y up; the image's rows are top-down (one flip, as viewport.rs does it).
    let top = h - (y0 + rows).min(h);
    let crop = image::imageops::crop_imm(img, x0, top, cols, rows).to_image();
    let big = image::imageops::resize(
        &crop,
        cols * CLOSEUP_ZOOM,
        rows * CLOSEUP_ZOOM,
        image::imageops::FilterType::Nearest,
    );
    image::DynamicImage::ImageRgb8(big).to_rgba8()
}

/// Figure 6: the plane by the three filters, the level map and close-ups of the far band.
pub fn figure() -> Figure {
    let size = PANEL;
    let m = minified(size);
    let from = grey_level();
    let contrast = m.passes.clone().map(|p| mean_contrast(&p, from));
    let edge = band_edge(&m.passes[2], from);
    let background = Vec3::from(crate::figure::BACKGROUND.map(|c| c as f32 / 255.0));
    let images = m.passes.clone().map(|p| p.to_image(background, |s| s.colour.truncate()));
    let dashed = Style { rgba: [80, 200, 255, 255], width: 1.5, dashed: true };
    let legend = t!("lesson5-minify-figure-1", from = from);
    let show = |img: &image::RgbImage| {
        let mut o = Overlay::from_image(img, 1);
        o.text_size = 13.0;
        if let Some(y) = edge {
            o.segment(Vec2::new(0.0, y as f32), Vec2::new(size.0 as f32, y as f32), dashed);
        }
        o.legend(&[&legend]);
        o.into_image()
    };
    let max_d = m.passes[2].values().map(|s| s.level).fold(0.0, f32::max).ceil().max(1.0);
    let heat = heatmap(size.0, size.1, (0.0, max_d), |x, y| m.passes[2].at(x, y).map(|s| s.level));
    let heat = {
        let mut o = Overlay::from_image(&heat, 1);
        if let Some(y) = edge {
            o.segment(Vec2::new(0.0, y as f32), Vec2::new(size.0 as f32, y as f32), dashed);
        }
        image::DynamicImage::ImageRgba8(o.into_image()).to_rgb8()
    };
    let bottom = m.passes[2].at(size.0 / 2, 0).map_or(f32::NAN, |s| s.level);
    let probe_y = edge.map_or(size.1 / 2, |y| y.saturating_sub(2));
    let far = m.passes[2].at(size.0 / 2, probe_y).map_or(f32::NAN, |s| s.level);
    // The close-ups: the centre 100 columns of the 30 rows from 8 below the dashed line up.
    let (cw, ch) = (100, 30);
    let y0 = edge.unwrap_or(size.1 / 2).saturating_sub(8);
    let x0 = size.0 / 2 - cw / 2;
    let mut cells = vec![
        Panel::new(show(&images[0]), t!("lesson5-minify-figure-2")),
        Panel::new(show(&images[1]), t!("lesson5-minify-figure-3")),
        Panel::new(show(&images[2]), t!("lesson5-minify-figure-4")),
        Panel::new(
            with_colorbar(&heat, (0.0, max_d), &t!("lesson5-minify-figure-5")),
            t!("lesson5-minify-figure-6"),
        ),
    ];
    for (img, name) in images.iter().zip([
        t!("lesson5-label-nearest"),
        t!("lesson5-label-bilinear"),
        t!("lesson5-label-trilinear"),
    ]) {
        cells.push(Panel::new(
            closeup(img, x0, y0, cw, ch),
            t!("lesson5-minify-figure-7", name = name, CLOSEUP_ZOOM = CLOSEUP_ZOOM),
        ));
    }
    let top = panels(&cells[..4], 2);
    let bottom_row = panels(&cells[4..], 3);
    let picture = stack(&top, &bottom_row);
    let c =
        |k: usize| t!("lesson5-minify-figure-8", v1 = format!("{:.3}", contrast[k].0), v2 = contrast[k].1);
    Figure {
        file: "lesson5_mipmap.png".into(),
        title: t!("lesson5-minify-figure-9"),
        caption: t!(
            "lesson5-minify-figure-10",
            CHECKER_TEXELS = CHECKER_TEXELS,
            CHECK_TEXELS = CHECK_TEXELS,
            v4 = size.0,
            v5 = size.1,
            levels = m.levels,
            from = from,
            v8 = 2 * CHECK_TEXELS,
            v10 = c(0),
            v11 = c(1),
            v12 = c(2),
            v13 = format_number(bottom),
            v14 = format_number(far),
            x0 = x0,
            v16 = x0 + cw - 1,
            y0 = y0,
            v18 = y0 + ch - 1,
            CLOSEUP_ZOOM = CLOSEUP_ZOOM
        ),
        tags: vec!["5.7", "5.5", "5.6", "5.8"],
        numbers: vec![
            Number::new(t!("lesson5-minify-figure-11"), m.levels),
            Number::new(t!("lesson5-minify-figure-12"), format!("{bottom:.3}")),
            Number::new(
                t!("lesson5-minify-figure-13", v1 = size.0 / 2, probe_y = probe_y),
                format!("{far:.3}"),
            ),
            Number::new(t!("lesson5-minify-figure-14", from = from), c(0)),
            Number::new(t!("lesson5-minify-figure-15", from = from), c(1)),
            Number::new(t!("lesson5-minify-figure-16", from = from), c(2)),
        ],
        picture: Picture::Png(picture),
    }
}

/// `top` above `bottom`, left-aligned, on the figures' background.
fn stack(top: &image::RgbaImage, bottom: &image::RgbaImage) -> image::RgbaImage {
    let w = top.width().max(bottom.width());
    let [r, g, b] = crate::figure::BACKGROUND;
    let mut out =
        image::RgbaImage::from_pixel(w, top.height() + bottom.height(), image::Rgba([r, g, b, 255]));
    image::imageops::overlay(&mut out, top, 0, 0);
    image::imageops::overlay(&mut out, bottom, 0, top.height() as i64);
    out
}
