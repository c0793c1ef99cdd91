//! The lesson's figures: jaggies and supersampling, the sample patterns on a zoomed pixel grid,
//! SSAA against MSAA, and the black edge of a per-pixel depth buffer. Every image is drawn by
//! `tutor::antialias` on the shared rasterizer.

use glam::{Vec2, Vec3};

use super::naive;
use super::scene::{self, COLOURS};
use crate::antialias::{Pattern, Resolve, Resolved, SampleBuffers};
use crate::figure::{format_number, heatmap, panels, with_colorbar, Panel};
use crate::lesson::{Figure, Number, Picture};
use crate::overlay::{Overlay, Style};
use crate::raster::PixelRect;

/// Output pixels per image pixel in the close-ups.
pub const ZOOM: u32 = 8;

/// The close-up: `side` pixels around the point where the green triangle's upper edge crosses
/// the blue one, kept inside the image.
pub fn closeup_rect(size: (u32, u32), side: u32) -> PixelRect {
    // The green edge from (2, 0, −2) to (0, 2, −2), a quarter of the way along, is over blue.
    let p = scene::project(Vec3::new(1.5, 0.5, -2.0), size);
    let side = side.min(size.0).min(size.1).max(1);
    let x0 = (p.x - side as f32 / 2.0).clamp(0.0, (size.0 - side) as f32) as u32;
    let y0 = (p.y - side as f32 / 2.0).clamp(0.0, (size.1 - side) as f32) as u32;
    PixelRect { x0, y0, x1: x0 + side - 1, y1: y0 + side - 1 }
}

/// A resolved image's close-up with the pixel grid.
fn zoomed(r: &Resolved, rect: PixelRect) -> image::RgbaImage {
    let mut o = Overlay::zoomed(&r.to_image(), rect, ZOOM);
    o.pixel_grid(Style::GRID);
    o.into_image()
}

/// Figure 1: the scene with one sample per pixel, and the close-up with 1, 2×2 and 4×4 samples.
pub fn jaggies(size: (u32, u32)) -> Figure {
    let rect = closeup_rect(size, 35);
    let patterns = [Pattern::centre(), Pattern::grid(2), Pattern::grid(4)];
    let images: Vec<Resolved> = patterns
        .iter()
        .map(|p| scene::samples(size, p).resolve(Resolve::Ssaa, scene::BACKGROUND, scene::flat))
        .collect();
    // Distinct colours in the close-up: 1 sample can only give the two triangles and black.
    let distinct = |r: &Resolved| {
        let mut seen: Vec<[u8; 3]> = Vec::new();
        for y in rect.y0..=rect.y1 {
            for x in rect.x0..=rect.x1 {
                let c = crate::framebuffer::to_rgb8(r.colour(x, y));
                if !seen.contains(&c) {
                    seen.push(c);
                }
            }
        }
        seen.len()
    };
    let counts: Vec<usize> = images.iter().map(distinct).collect();
    let zoom_full = (280 / size.0.max(size.1)).max(1);
    let mut whole = Overlay::from_image(&images[0].to_image(), zoom_full);
    let (a, b) =
        (Vec2::new(rect.x0 as f32, rect.y0 as f32), Vec2::new(rect.x1 as f32 + 1.0, rect.y1 as f32 + 1.0));
    whole.polygon(
        &[a, Vec2::new(b.x, a.y), b, Vec2::new(a.x, b.y)],
        Style::solid([255, 90, 90, 255], 2.0),
        None,
    );
    whole.text_size = 13.0;
    whole.legend(&["red square: the close-ups"]);
    let picture = panels(
        &[
            Panel::new(whole.into_image(), format!("1 sample, {}×{}", size.0, size.1)),
            Panel::new(zoomed(&images[0], rect), format!("1 sample: {} colours, jaggies", counts[0])),
            Panel::new(zoomed(&images[1], rect), format!("2×2 SSAA: {} colours", counts[1])),
            Panel::new(zoomed(&images[2], rect), format!("4×4 SSAA: {} colours", counts[2])),
        ],
        2,
    );
    Figure {
        file: "lesson8_jaggies.png".into(),
        title: "Jaggies, and supersampling that smooths them".into(),
        caption: format!(
            "The course's Assignment 2: a green triangle in front of a blue one, {}×{} pixels. With one sample \
             at each pixel centre a pixel is all green, all blue or black, so an edge becomes a staircase \
             (jaggies). Supersampling takes N samples per pixel (8.1), each with its own depth test (8.4), and \
             the pixel shows their mean (8.2): a pixel the edge crosses gets a mix, k/N of one colour. The \
             close-ups are columns {}–{} and rows {}–{} (y up), ×{ZOOM} with the pixel grid; they show {}, {} and \
             {} distinct colours with 1, 4 and 16 samples.",
            size.0, size.1, rect.x0, rect.x1, rect.y0, rect.y1, counts[0], counts[1], counts[2]
        ),
        tags: vec!["8.2", "8.1", "8.4"],
        numbers: vec![
            Number::new("distinct colours in the close-up, 1 / 4 / 16 samples", format!("{} / {} / {}", counts[0], counts[1], counts[2])),
            Number::new("shader runs, 1 / 4 / 16 samples (SSAA)", format!("{} / {} / {}", images[0].total_shades(), images[1].total_shades(), images[2].total_shades())),
        ],
        picture: Picture::Png(picture),
    }
}

/// Strong versions of the triangles' pale colours, for the sample dots.
const DOT_COLOURS: [[u8; 4]; 2] = [[40, 190, 60, 255], [50, 110, 235, 255]];

/// One pattern on a `rect` of pixels: each pixel its resolved colour, each sample a dot filled
/// with a strong colour of the triangle that won it, or a white ring where none did.
fn pattern_panel(buffers: &SampleBuffers, rect: PixelRect, zoom: u32) -> image::RgbaImage {
    let r = buffers.resolve(Resolve::Ssaa, scene::BACKGROUND, scene::flat);
    let mut o = Overlay::zoomed(&r.to_image(), rect, zoom);
    o.pixel_grid(Style::solid([255, 255, 255, 160], 1.0));
    let radius = (0.28 * zoom as f32 / (buffers.pattern.len() as f32).sqrt()).min(6.0);
    for y in rect.y0..=rect.y1 {
        for x in rect.x0..=rect.x1 {
            for (s, hit) in buffers.pattern.samples.iter().zip(buffers.at(x, y)) {
                let p = Vec2::new(x as f32, y as f32) + *s;
                match hit {
                    Some(hit) => {
                        o.point(p, radius + 1.0, Style::solid([0, 0, 0, 255], 1.0));
                        o.point(p, radius, Style::solid(DOT_COLOURS[hit.triangle], 1.0));
                    }
                    None => o.ring(p, radius, Style::solid([255, 255, 255, 255], 1.5)),
                }
            }
        }
    }
    o.into_image()
}

/// Figure 2: the sample patterns on a zoomed pixel grid, each sample marked by what it saw.
pub fn patterns(size: (u32, u32)) -> Figure {
    // Around the green triangle's right corner, over the blue one.
    let corner = scene::project(Vec3::new(2.0, 0.0, -2.0), size);
    let side = 6u32.min(size.0).min(size.1);
    let x0 = (corner.x - side as f32 / 2.0).clamp(0.0, (size.0 - side) as f32) as u32;
    let y0 = (corner.y - side as f32 / 2.0).clamp(0.0, (size.1 - side) as f32) as u32;
    let rect = PixelRect { x0, y0, x1: x0 + side - 1, y1: y0 + side - 1 };
    let zoom = 48;
    let patterns = [Pattern::centre(), Pattern::grid(2), Pattern::rotated_grid(), Pattern::grid(4)];
    let mut cells = Vec::new();
    let mut numbers = Vec::new();
    for p in &patterns {
        let buffers = scene::samples(size, p);
        let edge_pixels = (rect.y0..=rect.y1)
            .flat_map(|y| (rect.x0..=rect.x1).map(move |x| (x, y)))
            .filter(|&(x, y)| {
                let k = buffers.covered(x, y);
                let green = buffers.at(x, y).iter().filter(|h| h.is_some_and(|h| h.triangle == 0)).count();
                (k > 0 && k < p.len()) || (green > 0 && green < k)
            })
            .count();
        numbers.push(Number::new(format!("{}: close-up pixels of mixed samples", p.name), edge_pixels));
        cells.push(Panel::new(
            pattern_panel(&buffers, rect, zoom),
            format!("{}: {edge_pixels} mixed pixels", p.name),
        ));
    }
    let mut picture = panels(&cells, 2);
    {
        // The legend, under the panels.
        let (w, h) = (picture.width(), picture.height());
        let mut o = Overlay::blank(w, 60, crate::figure::BACKGROUND, 1.0);
        o.text_size = 14.0;
        o.text_box(
            10.0,
            8.0,
            "dot: a sample, filled by the triangle that won its depth test:",
            [255, 255, 255, 255],
        );
        o.text_box(
            10.0,
            32.0,
            "green = the front triangle, blue = the back one; white ring: no triangle",
            [255, 255, 255, 255],
        );
        let legend = o.into_image();
        let mut out = image::RgbaImage::from_pixel(w, h + legend.height(), image::Rgba([24, 24, 28, 255]));
        image::imageops::overlay(&mut out, &picture, 0, 0);
        image::imageops::overlay(&mut out, &legend, 0, h as i64);
        picture = out;
    }
    Figure {
        file: "lesson8_patterns.png".into(),
        title: "Sample patterns on the pixel grid".into(),
        caption: format!(
            "Pixels {}–{} × {}–{} of figure 1 (y up), ×{zoom}, around the green triangle's right corner over the blue one; each \
             pixel is the mean of its samples (8.2), and a mixed pixel is one whose samples saw different things. \
             One sample at the centre decides a whole pixel. The 2×2 grid (the course's Assignment 2) sits at \
             ((a + ½)/2, (b + ½)/2) (8.1); a near-horizontal edge crosses its samples two at a time, so it has \
             only 3 levels. Direct3D's rotated grid gives each of its 4 samples a row and a column of its own: 5 \
             levels for any edge near horizontal or vertical, at the same cost. The 4×4 grid has 17 levels and \
             costs 16 depth tests a pixel.",
            rect.x0, rect.x1, rect.y0, rect.y1
        ),
        tags: vec!["8.1", "8.2"],
        numbers,
        picture: Picture::Png(picture),
    }
}

/// Figure 3: SSAA and MSAA with 4 samples on the striped shader: the same edges, but MSAA
/// shades once per pixel and triangle, so the stripes inside stay aliased.
pub fn msaa(size: (u32, u32)) -> Figure {
    let rect = closeup_rect(size, 35);
    let buffers = scene::samples(size, &Pattern::rotated_grid());
    let ssaa = buffers.resolve(Resolve::Ssaa, scene::BACKGROUND, scene::striped);
    let msaa = buffers.resolve(Resolve::Msaa, scene::BACKGROUND, scene::striped);
    let flat_diff = {
        let a = buffers.resolve(Resolve::Ssaa, scene::BACKGROUND, scene::flat);
        let b = buffers.resolve(Resolve::Msaa, scene::BACKGROUND, scene::flat);
        a.colours.iter().zip(&b.colours).map(|(a, b)| (*a - *b).abs().max_element()).fold(0.0, f32::max)
    };
    let n = buffers.pattern.len() as f32;
    let in_rect = |x: u32, y: u32| x >= rect.x0 && x <= rect.x1 && y >= rect.y0 && y <= rect.y1;
    let shades = heatmap(rect.x1 - rect.x0 + 1, rect.y1 - rect.y0 + 1, (0.0, n), |x, y| {
        let (x, y) = (x + rect.x0, y + rect.y0);
        in_rect(x, y).then(|| msaa.shades_at(x, y) as f32)
    });
    let diff_at = |x: u32, y: u32| (ssaa.colour(x, y) - msaa.colour(x, y)).abs().max_element();
    let max_diff = (0..size.1)
        .flat_map(|y| (0..size.0).map(move |x| (x, y)))
        .map(|(x, y)| diff_at(x, y))
        .fold(0.0, f32::max);
    let diff =
        heatmap(rect.x1 - rect.x0 + 1, rect.y1 - rect.y0 + 1, (0.0, max_diff.max(1.0 / 255.0)), |x, y| {
            Some(diff_at(x + rect.x0, y + rect.y0))
        });
    let big = |img: &image::RgbImage| {
        let mut o = Overlay::from_image(img, ZOOM);
        o.pixel_grid(Style::GRID);
        image::DynamicImage::ImageRgba8(o.into_image()).to_rgb8()
    };
    let picture = panels(
        &[
            Panel::new(zoomed(&ssaa, rect), "SSAA 4×: shaded at each sample"),
            Panel::new(zoomed(&msaa, rect), "MSAA 4×: shaded once per pixel and triangle"),
            Panel::new(
                with_colorbar(&big(&shades), (0.0, n), "shader runs"),
                "MSAA: shader runs per pixel (8.3)",
            ),
            Panel::new(
                with_colorbar(&big(&diff), (0.0, max_diff.max(1.0 / 255.0)), "|SSAA − MSAA|"),
                "difference, max over RGB",
            ),
        ],
        2,
    );
    let (s_total, m_total) = (ssaa.total_shades(), msaa.total_shades());
    Figure {
        file: "lesson8_msaa.png".into(),
        title: "SSAA against MSAA: coverage per sample, one shade per pixel".into(),
        caption: format!(
            "Both with Direct3D's 4 rotated-grid samples and a depth test at each (8.4); the shader draws diagonal \
             stripes about 2 pixels wide inside each triangle. SSAA runs the shader at every covered sample: {s_total} \
             runs for the whole image. MSAA tests coverage and depth per sample but runs the shader once per pixel \
             and triangle, at the first sample the triangle covers, and gives that colour to all the samples it \
             won (8.3): {m_total} runs, {:.1}× fewer. The triangles' edges come out the same (the heat map: 1 \
             run inside a triangle, 2 where an edge splits a pixel); the stripes' edges inside stay jagged, since \
             one shade per pixel is one sample of the shading. With the course's flat colours SSAA and MSAA differ by at most \
             {} over the image; with the stripes by up to {}.",
            s_total as f64 / m_total.max(1) as f64,
            format_number(flat_diff),
            format_number(max_diff)
        ),
        tags: vec!["8.3", "8.2", "8.4"],
        numbers: vec![
            Number::new("shader runs, SSAA 4×", s_total),
            Number::new("shader runs, MSAA 4×", m_total),
            Number::new("max |SSAA − MSAA|, flat colours", format!("{flat_diff:.2e}")),
            Number::new("max |SSAA − MSAA|, stripes", format_number(max_diff)),
        ],
        picture: Picture::Png(picture),
    }
}

/// Figure 4: a depth per pixel against a depth per sample, 2×2 samples as in Assignment 2.
pub fn black_edges(size: (u32, u32)) -> Figure {
    let rect = closeup_rect(size, 35);
    let pattern = Pattern::grid(2);
    let naive = naive::per_pixel_depth(&scene::triangles(size), size, &pattern, |t| COLOURS[t]);
    let buffers = scene::samples(size, &pattern);
    let right = buffers.resolve(Resolve::Ssaa, scene::BACKGROUND, scene::flat);
    let seam = seam(&buffers, &naive, &right);
    let (px, k, bad, good) = seam;
    let marked = |r: &Resolved| {
        let mut o = Overlay::zoomed(&r.to_image(), rect, ZOOM);
        o.pixel_grid(Style::GRID);
        let centre = Vec2::new(px.0 as f32 + 0.5, px.1 as f32 + 0.5);
        o.ring(centre, ZOOM as f32 * 0.9, Style::solid([255, 60, 60, 255], 2.0));
        o.text_size = 13.0;
        o.legend(&[&format!("red ring: pixel {px:?}, green on {k} of 4 samples")]);
        o.into_image()
    };
    let picture = panels(
        &[
            Panel::new(marked(&naive), "one depth per pixel: black edge ✗"),
            Panel::new(marked(&right), "a depth per sample (8.4) ✓"),
        ],
        2,
    );
    Figure {
        file: "lesson8_black_edges.png".into(),
        title: "The black edge of a per-pixel depth buffer".into(),
        caption: format!(
            "A common first attempt at Assignment 2 keeps one depth per pixel: each triangle, drawn alone with \
             2×2 samples, paints k/4 of its colour into the pixels it partly covers and writes its depth there. \
             Where the green triangle's edge crosses the blue one, the blue triangle behind then fails the \
             pixel's depth test, so the part of the pixel green does not cover stays black: a dark seam along \
             the edge (left). Keeping a colour and a depth per sample (8.4) and averaging at the end (8.2) mixes \
             green with the blue behind it (right). At pixel {px:?}, green covers {k} of 4 samples and blue the \
             rest: per pixel {}, per sample {} (mean RGB).",
            format_number(bad),
            format_number(good)
        ),
        tags: vec!["8.4", "8.2"],
        numbers: vec![
            Number::new("seam pixel", format!("{px:?}, green covers {k} of 4")),
            Number::new("its mean RGB, one depth per pixel", format!("{bad:.3}")),
            Number::new("its mean RGB, a depth per sample", format!("{good:.3}")),
        ],
        picture: Picture::Png(picture),
    }
}

/// The pixel where green covers some samples and blue the others, the one the naive buffer
/// darkens most: (pixel, green samples, naive mean RGB, right mean RGB).
pub fn seam(buffers: &SampleBuffers, naive: &Resolved, right: &Resolved) -> ((u32, u32), usize, f32, f32) {
    let mean = |c: Vec3| (c.x + c.y + c.z) / 3.0;
    let mut best = ((0, 0), 0, 0.0, 0.0);
    let mut worst_drop = f32::NEG_INFINITY;
    for y in 0..buffers.height() {
        for x in 0..buffers.width() {
            let hits = buffers.at(x, y);
            let green = hits.iter().filter(|h| h.is_some_and(|h| h.triangle == 0)).count();
            let blue = hits.iter().filter(|h| h.is_some_and(|h| h.triangle == 1)).count();
            if green == 0 || blue == 0 || green + blue != hits.len() {
                continue;
            }
            let (bad, good) = (mean(naive.colour(x, y)), mean(right.colour(x, y)));
            if good - bad > worst_drop {
                worst_drop = good - bad;
                best = ((x, y), green, bad, good);
            }
        }
    }
    best
}
