//! `tutor raster SCENE.json --out DIR`: rasterizes clip-space triangles (the format:
//! the README's "Your own triangles: the clip-space scene format") with the shared rasterizer and writes the raw buffers as `.npy`
//! (row 0 at the top) and annotated debug images, so a learner can check the rasterizer's
//! numbers against their own.
//!
//! Uncovered pixels hold: `count` 0, `id` −1, `depth` 1.0 (the far plane, as a cleared depth
//! buffer in window space), and 0 in every channel of `attr_*` and `tex_*`. Triangles are
//! clipped as OpenGL clips them (near and far planes, w > 0, a guard band: `src/raster/clip.rs`),
//! so every depth written lies in [0, 1].

use crate::stages::Reference;
use std::path::{Path, PathBuf};

use anyhow::Context;
use glam::{Vec2, Vec3, Vec4};

use crate::figure::{self, Panel};
use crate::framebuffer::{buffer_to_image, Framebuffer};
use crate::output_set::OutputSet;
use crate::overlay::{Anchor, Overlay, Style};
use crate::raster::{self, Cull, DrawStats, RasterSettings, ScreenTriangle, Skip};
use crate::report::png_bytes;
use crate::scene_file::SceneFile;
use crate::texture::Texture;
use crate::varyings::Interpolation;
use crate::viewport::image_row_of_pixel;
use crate::{npy, text};

/// Outputs written only when the scene has a texture (removed from `out` when it has none, so
/// they cannot be mistaken for this scene's).
const TEXTURE_OUTPUTS: [&str; 3] = ["tex_nearest.npy", "tex_linear.npy", "debug_texture.png"];

/// At most this many triangles get their index written at their centroid.
const MAX_LABELS: usize = 64;

/// What `tutor raster` computed; every buffer is H×W in **image order** (row 0 at the top),
/// the order of the `.npy` files.
#[derive(Clone, Debug)]
pub struct Rasterized {
    /// Image width.
    pub width: u32,
    /// Image height.
    pub height: u32,
    /// Covered pixel centres per pixel over all triangles, without the depth test.
    pub count: Vec<i32>,
    /// The triangle that won the depth test, −1 for none.
    pub id: Vec<i32>,
    /// Window depth `(z_ndc + 1)/2` of the winner, 1.0 where none.
    pub depth: Vec<f32>,
    /// (3.2) Perspective-correct `attr` of the winner, 0 where none.
    pub attr_persp: Vec<Vec4>,
    /// (3.1) Screen-space (naive) `attr` of the winner, 0 where none.
    pub attr_noperspective: Vec<Vec4>,
    /// Nearest and bilinear texture samples at the perspective-correct (u, v), with a texture.
    pub texture: Option<(Vec<Vec4>, Vec<Vec4>)>,
    /// What happened to the triangles.
    pub stats: DrawStats,
    /// The on-screen pieces (one per triangle, more when clipping cut it), with their
    /// triangle's index and whether it was cut.
    pub pieces: Vec<(usize, ScreenTriangle, bool)>,
    /// The skipped triangles and why.
    pub skipped: Vec<(usize, Skip)>,
}

impl Rasterized {
    /// Number of pixels some triangle covers.
    pub fn covered(&self) -> usize {
        self.id.iter().filter(|&&i| i >= 0).count()
    }

    /// Index into the buffers of image column `col`, row `row` (row 0 at the top).
    pub fn at(&self, col: u32, row: u32) -> usize {
        row as usize * self.width as usize + col as usize
    }
}

/// Reorders a screen-order buffer (row 0 at the bottom) into image order (row 0 at the top).
fn image_order<T: Copy>(width: u32, height: u32, screen: &[T]) -> Vec<T> {
    let w = width as usize;
    (0..height)
        .flat_map(|row| {
            let y = image_row_of_pixel(row, height) as usize;
            screen[y * w..(y + 1) * w].iter().copied()
        })
        .collect()
}

/// Rasterizes `scene`: the fragment count without a depth test, then one [`raster::draw`]
/// whose shader records both interpolations of `attr` for the fragment that wins.
pub fn rasterize(scene: &SceneFile, texture: Option<&Texture>) -> Rasterized {
    rasterize_threads(scene, texture, 1)
}

/// [`rasterize`] with the draw on `threads` threads: the same buffers for every number.
pub fn rasterize_threads(scene: &SceneFile, texture: Option<&Texture>, threads: usize) -> Rasterized {
    let (width, height) = (scene.width, scene.height);
    let n = width as usize * height as usize;
    let mut count = vec![0i32; n];
    let (mut pieces, mut skipped) = (Vec::new(), Vec::new());
    for (t, tri) in scene.triangles.iter().enumerate() {
        match raster::prepare(tri, width, height, Cull::None) {
            Ok((prepared, clipped)) => {
                for piece in prepared {
                    piece.screen.for_each_covered(width, height, |x, y, _| {
                        count[y as usize * width as usize + x as usize] += 1;
                    });
                    pieces.push((t, piece.screen, clipped));
                }
            }
            Err(skip) => skipped.push((t, skip)),
        }
    }

    let mut fb = Framebuffer::new(width, height);
    // Per pixel, the winner's attr interpolated both ways.
    let mut both = vec![(Vec4::ZERO, Vec4::ZERO); n];
    let settings = RasterSettings { interpolation: Interpolation::PerspectiveCorrect, cull: Cull::None };
    let tris = scene.triangles.iter().copied();
    let mut scratch = raster::DrawScratch::default();
    let stats = raster::draw_threads_keeping(
        &Reference,
        &mut fb,
        &mut scratch,
        tris,
        &settings,
        threads,
        &mut both,
        |frag| {
            // (3.2) The draw's own weights are the perspective-correct ones ...
            let persp = frag.varyings.attr;
            // (3.1) ... and the screen-space barycentrics give the naive interpolation.
            let naive = frag.interpolate(Interpolation::Naive).attr;
            (frag.varyings.attr.truncate(), (persp, naive))
        },
    );
    let (persp, naive): (Vec<Vec4>, Vec<Vec4>) = both.into_iter().unzip();
    // Window depth: NDC z ∈ [−1, 1] → [0, 1]; a cleared pixel is the far plane, 1.0.
    // Clipping keeps z_ndc in [−1, 1]; interpolation may step an ulp past it, and OpenGL
    // clamps window depth to [0, 1].
    let depth: Vec<f32> = fb
        .depth
        .iter()
        .map(|&z| if z.is_finite() { ((z + 1.0) / 2.0).clamp(0.0, 1.0) } else { 1.0 })
        .collect();

    let id = image_order(width, height, &fb.id);
    let attr_persp = image_order(width, height, &persp);
    let texture = texture.map(|tex| {
        let sample = |sampler: &dyn Fn(Vec2) -> Vec4| -> Vec<Vec4> {
            id.iter()
                .zip(&attr_persp)
                .map(|(&id, a)| if id >= 0 { sampler(a.truncate().truncate()) } else { Vec4::ZERO })
                .collect()
        };
        // (5.1) nearest and (5.3) bilinear, at (u, v) = (attr[0], attr[1]).
        (sample(&|uv| tex.nearest(uv)), sample(&|uv| tex.bilinear(uv)))
    });
    Rasterized {
        width,
        height,
        count: image_order(width, height, &count),
        id,
        depth: image_order(width, height, &depth),
        attr_persp,
        attr_noperspective: image_order(width, height, &naive),
        texture,
        stats,
        pieces,
        skipped,
    }
}

/// Reads `scene`, rasterizes it and writes its buffers and debug images into `out`; prints a
/// summary and returns the paths written. Everything is computed and encoded in memory first,
/// then written all or nothing: on any failure `out` is left as it was.
pub fn run(scene: &Path, out: &Path) -> anyhow::Result<Vec<PathBuf>> {
    run_threads(scene, out, 1)
}

/// [`run`] with the draw on `threads` threads (the files are the same for every number).
pub fn run_threads(scene: &Path, out: &Path, threads: usize) -> anyhow::Result<Vec<PathBuf>> {
    let scene = SceneFile::load(scene)?;
    let texture = match &scene.texture {
        Some(path) => Some(Texture::load(path).with_context(|| {
            crate::t!("raster-texture-unusable", scene = scene.path.display(), texture = path.display())
        })?),
        None => None,
    };
    let result = rasterize_threads(&scene, texture.as_ref(), threads);
    let files = outputs(&result, texture.as_ref());
    let written = write_all(out, files, result.texture.is_none())?;
    println!("{}", summary(&scene, &result, texture.as_ref()));
    Ok(written)
}

/// Writes every file, or none ([`OutputSet`]): a failure leaves `out` as it was.
fn write_all(
    out: &Path,
    files: Vec<(&str, Vec<u8>)>,
    remove_texture_outputs: bool,
) -> anyhow::Result<Vec<PathBuf>> {
    let mut set = OutputSet::new();
    for (name, bytes) in files {
        set.add(out.join(name), bytes);
    }
    if remove_texture_outputs {
        for name in TEXTURE_OUTPUTS {
            set.remove(out.join(name));
        }
    }
    Ok(set.commit()?)
}

/// The terminal summary: triangles, what was cut or skipped, coverage.
pub fn summary(scene: &SceneFile, r: &Rasterized, texture: Option<&Texture>) -> String {
    let s = &r.stats;
    let mut text = [
        crate::t!(
            "raster-summary-scene",
            path = scene.path.display(),
            w = r.width,
            h = r.height,
            triangles = s.triangles
        ),
        crate::t!(
            "raster-summary-skipped",
            clipped = s.clipped,
            skipped = s.skipped(),
            non_finite = s.non_finite,
            behind = s.behind_near,
            beyond = s.beyond_far,
            outside = s.outside,
            degenerate = s.degenerate
        ),
        crate::t!(
            "raster-summary-covered",
            covered = r.covered(),
            pixels = r.width as usize * r.height as usize,
            fragments = s.fragments,
            shaded = s.shaded
        ),
    ]
    .join("\n  ");
    if let (Some(path), Some(tex)) = (&scene.texture, texture) {
        text += "\n  ";
        text += &crate::t!("raster-summary-texture", path = path.display(), w = tex.width, h = tex.height);
    }
    text
}

/// Every output file of `tutor raster`, encoded in memory: `.npy` buffers, `coverage.png`,
/// debug images (with their names). Nothing is written here.
pub fn outputs(r: &Rasterized, texture: Option<&Texture>) -> Vec<(&'static str, Vec<u8>)> {
    let (h, w) = (r.height as u64, r.width as u64);
    let flat = |v: &[Vec4]| -> Vec<f32> { v.iter().flat_map(|a| a.to_array()).collect() };
    let coverage = image::GrayImage::from_fn(r.width, r.height, |x, row| {
        image::Luma([if r.id[r.at(x, row)] >= 0 { 255 } else { 0 }])
    });
    let mut coverage_png = Vec::new();
    coverage
        .write_to(&mut std::io::Cursor::new(&mut coverage_png), image::ImageFormat::Png)
        .expect("PNG encoding into memory does not fail");
    let mut files = vec![
        ("coverage.png", coverage_png),
        ("count.npy", npy::to_bytes(&[h, w], &r.count)),
        ("id.npy", npy::to_bytes(&[h, w], &r.id)),
        ("depth.npy", npy::to_bytes(&[h, w], &r.depth)),
        ("attr_persp.npy", npy::to_bytes(&[h, w, 4], &flat(&r.attr_persp))),
        ("attr_noperspective.npy", npy::to_bytes(&[h, w, 4], &flat(&r.attr_noperspective))),
    ];
    if let Some((nearest, linear)) = &r.texture {
        files.push(("tex_nearest.npy", npy::to_bytes(&[h, w, 4], &flat(nearest))));
        files.push(("tex_linear.npy", npy::to_bytes(&[h, w, 4], &flat(linear))));
    }
    files.push(("debug_triangles.png", png_bytes(&debug_triangles(r))));
    files.push(("debug_depth.png", png_bytes(&debug_depth(r))));
    files.push(("debug_attr.png", png_bytes(&debug_attr(r))));
    if let (Some(tex), Some(_)) = (texture, &r.texture) {
        files.push(("debug_texture.png", png_bytes(&debug_texture(r, tex))));
    }
    files
}

/// Output pixels per scene pixel, so that small scenes are drawn large enough to read.
fn zoom_of(r: &Rasterized) -> u32 {
    480u32.div_ceil(r.width.max(r.height)).clamp(1, 40)
}

/// A distinct, light colour per triangle index (hues a golden angle apart).
fn id_colour(id: i32) -> Vec3 {
    let h = (id as f32 * 0.618_034).fract() * 6.0;
    let (s, v) = (0.5, 0.85);
    let c = v * s;
    let x = c * (1.0 - (h % 2.0 - 1.0).abs());
    let (r, g, b) = match h as u32 {
        0 => (c, x, 0.0),
        1 => (x, c, 0.0),
        2 => (0.0, c, x),
        3 => (0.0, x, c),
        4 => (x, 0.0, c),
        _ => (c, 0.0, x),
    };
    Vec3::new(r, g, b) + Vec3::splat(v - c)
}

/// An image (rows top-down) of a per-pixel buffer, uncovered pixels in the background colour.
fn buffer_image(r: &Rasterized, f: impl Fn(usize) -> Vec3) -> image::RgbImage {
    let background = Vec3::from(figure::BACKGROUND.map(|c| c as f32 / 255.0));
    buffer_to_image(r.width, r.height, |x, y| {
        let i = r.at(x, image_row_of_pixel(y, r.height));
        if r.id[i] >= 0 {
            f(i)
        } else {
            background
        }
    })
}

/// Draws every on-screen piece's edges; pieces of triangles cut by clipping in cyan.
fn draw_edges(overlay: &mut Overlay, r: &Rasterized, style: Style) {
    for (_, screen, clipped) in &r.pieces {
        let corners = screen.v.map(|p| p.truncate());
        let style = if *clipped { Style::EDGE_2.with_width(style.width) } else { style };
        overlay.polygon(&corners, style, None);
    }
}

/// `img` with a one-pixel grey frame, so the image's edge shows against the background.
fn framed(img: &image::RgbaImage) -> image::RgbaImage {
    let mut out =
        image::RgbaImage::from_pixel(img.width() + 2, img.height() + 2, image::Rgba([110, 110, 118, 255]));
    image::imageops::replace(&mut out, img, 1, 1);
    out
}

/// An RGB image as RGBA.
fn rgba(img: &image::RgbImage) -> image::RgbaImage {
    image::DynamicImage::ImageRgb8(img.clone()).to_rgba8()
}

/// A figure: a title above `img` and lines of notes below it.
fn annotated(title: &str, img: &image::RgbaImage, notes: &[String]) -> image::RgbaImage {
    let (title_size, note_size, pad) = (17.0, 14.0, 10.0);
    let title_h = text::measure("Ag", title_size).1 + 8.0;
    let note_h = text::measure("Ag", note_size).1 + 4.0;
    let text_w = notes
        .iter()
        .map(|n| text::measure(n, note_size).0)
        .fold(text::measure(title, title_size).0, f32::max);
    let width = (img.width() as f32).max(text_w) + 2.0 * pad;
    let height = pad + title_h + img.height() as f32 + pad + notes.len() as f32 * note_h + pad;
    let mut canvas =
        Overlay::blank(width.ceil() as u32, height.ceil() as u32, figure::BACKGROUND, 1.0).into_pixmap();
    let white = [240, 240, 240, 255];
    text::draw_text(&mut canvas, pad, pad, title, title_size, white);
    let pix = crate::overlay::image_to_pixmap(img);
    let paint = tiny_skia::PixmapPaint::default();
    canvas.draw_pixmap(
        pad as i32,
        (pad + title_h) as i32,
        pix.as_ref(),
        &paint,
        tiny_skia::Transform::identity(),
        None,
    );
    let mut y = pad + title_h + img.height() as f32 + pad;
    for note in notes {
        text::draw_text(&mut canvas, pad, y, note, note_size, [200, 200, 200, 255]);
        y += note_h;
    }
    crate::overlay::pixmap_to_image(&canvas)
}

/// The area-weighted centroid of triangle `t`'s on-screen pieces.
fn centroid(r: &Rasterized, t: usize) -> Option<Vec2> {
    let (mut sum, mut area) = (Vec2::ZERO, 0.0);
    for (_, screen, _) in r.pieces.iter().filter(|p| p.0 == t) {
        let a = screen.area2.abs();
        sum += (screen.v[0] + screen.v[1] + screen.v[2]).truncate() / 3.0 * a;
        area += a;
    }
    (area > 0.0).then(|| sum / area)
}

/// `debug_triangles.png`: the id buffer coloured per triangle, edges, indices at centroids.
fn debug_triangles(r: &Rasterized) -> image::RgbaImage {
    let zoom = zoom_of(r);
    let img = buffer_image(r, |i| id_colour(r.id[i]));
    let mut overlay = Overlay::from_image(&img, zoom);
    draw_edges(&mut overlay, r, Style::EDGE.with_width(1.5));
    if zoom >= 8 {
        overlay.pixel_grid(Style::GRID);
    }
    let labelled = r.stats.triangles <= MAX_LABELS;
    if labelled {
        let (w, h) = (r.width as f32, r.height as f32);
        // Triangles with the same centroid (a copy of another, say) share one label "0, 3".
        let mut labels: Vec<(Vec2, Vec<String>)> = Vec::new();
        for t in 0..r.stats.triangles {
            let Some(c) = centroid(r, t) else { continue };
            let c = c.clamp(Vec2::splat(0.5), Vec2::new(w - 0.5, h - 0.5));
            match labels.iter_mut().find(|(p, _)| p.distance(c) * (zoom as f32) < 12.0) {
                Some((_, names)) => names.push(t.to_string()),
                None => labels.push((c, vec![t.to_string()])),
            }
        }
        for (c, names) in labels {
            overlay.label(c, &names.join(", "), Anchor::Centre);
        }
    }
    let s = &r.stats;
    let mut notes = vec![
        crate::t!(
            "raster-tri-counts",
            triangles = s.triangles,
            covered = r.covered(),
            pixels = r.width * r.height
        ),
        crate::t!("raster-tri-colour"),
        if labelled { crate::t!("raster-tri-number") } else { crate::t!("raster-tri-too-many") },
        crate::t!("raster-tri-yellow"),
        crate::t!("raster-tri-cyan", clipped = s.clipped),
    ];
    if !r.skipped.is_empty() {
        let list: Vec<String> =
            r.skipped.iter().take(8).map(|(t, why)| format!("{t} ({})", skip_reason(*why))).collect();
        let more = if r.skipped.len() > 8 { ", …" } else { "" };
        notes.push(crate::t!("raster-tri-skipped", list = format!("{}{more}", list.join(", "))));
    }
    annotated(&crate::t!("raster-tri-title"), &framed(&overlay.into_image()), &notes)
}

/// Why a triangle was skipped, in words.
fn skip_reason(skip: Skip) -> String {
    crate::t!(match skip {
        Skip::NonFinite => "raster-skip-non-finite",
        Skip::BehindNear => "raster-skip-behind-near",
        Skip::BeyondFar => "raster-skip-beyond-far",
        Skip::Outside => "raster-skip-outside",
        Skip::Degenerate => "raster-skip-degenerate",
        Skip::Culled => "raster-skip-culled",
    })
}

/// `debug_depth.png`: window depth of the winner as a heat map with a colour bar.
fn debug_depth(r: &Rasterized) -> image::RgbaImage {
    let covered: Vec<f32> = (0..r.depth.len()).filter(|&i| r.id[i] >= 0).map(|i| r.depth[i]).collect();
    let lo = covered.iter().copied().fold(f32::INFINITY, f32::min);
    let hi = covered.iter().copied().fold(f32::NEG_INFINITY, f32::max);
    let range = if covered.is_empty() {
        (0.0, 1.0)
    } else if hi - lo < 1e-6 {
        (lo - 0.01, hi + 0.01)
    } else {
        (lo, hi)
    };
    let heat = figure::heatmap(r.width, r.height, range, |x, y| {
        let i = r.at(x, image_row_of_pixel(y, r.height));
        (r.id[i] >= 0).then(|| r.depth[i])
    });
    let mut overlay = Overlay::from_image(&heat, zoom_of(r));
    draw_edges(&mut overlay, r, Style::WIRE);
    let heat = image::DynamicImage::ImageRgba8(framed(&overlay.into_image())).to_rgb8();
    let notes = [
        crate::t!(
            "raster-depth-span",
            lo = figure::format_number(lo.min(hi)),
            hi = figure::format_number(hi.max(lo))
        ),
        crate::t!("raster-depth-uncovered"),
        crate::t!("raster-depth-affine"),
        crate::t!("raster-depth-exact"),
    ];
    annotated(
        &crate::t!("raster-depth-title"),
        &figure::with_colorbar(&heat, range, &crate::t!("raster-depth-bar")),
        &notes,
    )
}

/// A scene-sized RGB image enlarged for reading.
fn enlarged(r: &Rasterized, img: &image::RgbImage) -> image::RgbImage {
    let z = zoom_of(r);
    image::imageops::resize(img, r.width * z, r.height * z, image::imageops::FilterType::Nearest)
}

/// `debug_attr.png`: attr rgb both ways side by side, and where they differ.
fn debug_attr(r: &Rasterized) -> image::RgbaImage {
    let persp = enlarged(r, &buffer_image(r, |i| r.attr_persp[i].truncate()));
    let naive = enlarged(r, &buffer_image(r, |i| r.attr_noperspective[i].truncate()));
    let diff: Vec<f32> =
        r.attr_persp.iter().zip(&r.attr_noperspective).map(|(a, b)| (*a - *b).abs().max_element()).collect();
    let (worst, max) =
        diff.iter().enumerate().fold((0, 0.0f32), |m, (i, &d)| if d > m.1 { (i, d) } else { m });
    let heat = figure::heatmap(r.width, r.height, (0.0, max.max(1e-6)), |x, y| {
        let i = r.at(x, image_row_of_pixel(y, r.height));
        (r.id[i] >= 0).then(|| diff[i])
    });
    let (col, row) = (worst as u32 % r.width, worst as u32 / r.width);
    let mut marked = Overlay::from_image(&heat, zoom_of(r));
    if max > 0.0 {
        let centre = Vec2::new(col as f32 + 0.5, image_row_of_pixel(row, r.height) as f32 + 0.5);
        marked.ring(centre, 7.0, Style::MARK);
    }
    let heat = image::DynamicImage::ImageRgba8(framed(&marked.into_image())).to_rgb8();
    let heat = figure::with_colorbar(&heat, (0.0, max.max(1e-6)), &crate::t!("raster-attr-bar"));
    let grid = figure::panels(
        &[
            Panel::new(framed(&rgba(&persp)), crate::t!("raster-attr-persp")),
            Panel::new(framed(&rgba(&naive)), crate::t!("raster-attr-naive")),
            Panel::new(heat, crate::t!("raster-attr-diff")),
        ],
        3,
    );
    let notes = [
        crate::t!("raster-attr-rgb"),
        crate::t!("raster-attr-largest", max = figure::format_number(max), col = col, row = row),
    ];
    annotated(&crate::t!("raster-attr-title"), &grid, &notes)
}

/// `debug_texture.png`: the texture sampled nearest and bilinear at the perspective-correct uv.
fn debug_texture(r: &Rasterized, tex: &Texture) -> image::RgbaImage {
    let (nearest, linear) = r.texture.as_ref().expect("only called with a texture");
    let panel = |samples: &[Vec4]| enlarged(r, &buffer_image(r, |i| samples[i].truncate()));
    let grid = figure::panels(
        &[
            Panel::new(framed(&rgba(&panel(nearest))), crate::t!("raster-tex-nearest")),
            Panel::new(framed(&rgba(&panel(linear))), crate::t!("raster-tex-linear")),
        ],
        2,
    );
    let notes = [crate::t!("raster-tex-sampled", w = tex.width, h = tex.height), crate::t!("raster-tex-uv")];
    annotated(&crate::t!("raster-tex-title"), &grid, &notes)
}
