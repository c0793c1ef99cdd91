//! The lesson's figures: jaggies and supersampling, the sample patterns on a zoomed pixel grid,
//! SSAA against MSAA, and the black edge of a per-pixel depth buffer. Every image is drawn by
//! `tutor::antialias` on the shared rasterizer.

use crate::t;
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
    whole.legend(&[&t!("lesson8-figures-jaggies-1")]);
    let picture = panels(
        &[
            Panel::new(whole.into_image(), t!("lesson8-figures-jaggies-2", v1 = size.0, v2 = size.1)),
            Panel::new(zoomed(&images[0], rect), t!("lesson8-figures-jaggies-3", v1 = counts[0])),
            Panel::new(zoomed(&images[1], rect), t!("lesson8-figures-jaggies-4", v1 = counts[1])),
            Panel::new(zoomed(&images[2], rect), t!("lesson8-figures-jaggies-5", v1 = counts[2])),
        ],
        2,
    );
    Figure {
        file: "lesson8_jaggies.png".into(),
        title: t!("lesson8-figures-jaggies-6"),
        caption: t!(
            "lesson8-figures-jaggies-7",
            v1 = size.0,
            v2 = size.1,
            x0 = rect.x0,
            x1 = rect.x1,
            y0 = rect.y0,
            y1 = rect.y1,
            ZOOM = ZOOM,
            v8 = counts[0],
            v9 = counts[1],
            v10 = counts[2]
        ),
        tags: vec!["8.2", "8.1", "8.4"],
        numbers: vec![
            Number::new(
                t!("lesson8-figures-jaggies-8"),
                format!("{} / {} / {}", counts[0], counts[1], counts[2]),
            ),
            Number::new(
                t!("lesson8-figures-jaggies-9"),
                format!(
                    "{} / {} / {}",
                    images[0].total_shades(),
                    images[1].total_shades(),
                    images[2].total_shades()
                ),
            ),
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
        numbers.push(Number::new(t!("lesson8-figures-patterns-1", name = p.name), edge_pixels));
        cells.push(Panel::new(
            pattern_panel(&buffers, rect, zoom),
            t!("lesson8-figures-patterns-2", name = p.name, edge_pixels = edge_pixels),
        ));
    }
    let mut picture = panels(&cells, 2);
    {
        // The legend, under the panels.
        let (w, h) = (picture.width(), picture.height());
        let mut o = Overlay::blank(w, 60, crate::figure::BACKGROUND, 1.0);
        o.text_size = 14.0;
        o.text_box(10.0, 8.0, &t!("lesson8-figures-patterns-3"), [255, 255, 255, 255]);
        o.text_box(10.0, 32.0, &t!("lesson8-figures-patterns-4"), [255, 255, 255, 255]);
        let legend = o.into_image();
        let mut out = image::RgbaImage::from_pixel(w, h + legend.height(), image::Rgba([24, 24, 28, 255]));
        image::imageops::overlay(&mut out, &picture, 0, 0);
        image::imageops::overlay(&mut out, &legend, 0, h as i64);
        picture = out;
    }
    Figure {
        file: "lesson8_patterns.png".into(),
        title: t!("lesson8-figures-patterns-5"),
        caption: t!(
            "lesson8-figures-patterns-6",
            x0 = rect.x0,
            x1 = rect.x1,
            y0 = rect.y0,
            y1 = rect.y1,
            zoom = zoom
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
            Panel::new(zoomed(&ssaa, rect), t!("lesson8-figures-msaa-1")),
            Panel::new(zoomed(&msaa, rect), t!("lesson8-figures-msaa-2")),
            Panel::new(
                with_colorbar(&big(&shades), (0.0, n), &t!("lesson8-figures-msaa-3")),
                t!("lesson8-figures-msaa-4"),
            ),
            Panel::new(
                with_colorbar(&big(&diff), (0.0, max_diff.max(1.0 / 255.0)), &t!("lesson8-figures-msaa-5")),
                t!("lesson8-figures-msaa-6"),
            ),
        ],
        2,
    );
    let (s_total, m_total) = (ssaa.total_shades(), msaa.total_shades());
    Figure {
        file: "lesson8_msaa.png".into(),
        title: t!("lesson8-figures-msaa-7"),
        caption: t!(
            "lesson8-figures-msaa-8",
            s_total = s_total,
            m_total = m_total,
            v3 = format!("{:.1}", s_total as f64 / m_total.max(1) as f64),
            v4 = format_number(flat_diff),
            v5 = format_number(max_diff)
        ),
        tags: vec!["8.3", "8.2", "8.4"],
        numbers: vec![
            Number::new(t!("lesson8-figures-msaa-9"), s_total),
            Number::new(t!("lesson8-figures-msaa-10"), m_total),
            Number::new(t!("lesson8-figures-msaa-11"), format!("{flat_diff:.2e}")),
            Number::new(t!("lesson8-figures-msaa-12"), format_number(max_diff)),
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
        o.legend(&[&t!("lesson8-figures-black-edges-1", px = format!("{:?}", px), k = k)]);
        o.into_image()
    };
    let picture = panels(
        &[
            Panel::new(marked(&naive), t!("lesson8-figures-black-edges-2")),
            Panel::new(marked(&right), t!("lesson8-figures-black-edges-3")),
        ],
        2,
    );
    Figure {
        file: "lesson8_black_edges.png".into(),
        title: t!("lesson8-figures-black-edges-4"),
        caption: t!(
            "lesson8-figures-black-edges-5",
            px = format!("{:?}", px),
            k = k,
            v3 = format_number(bad),
            v4 = format_number(good)
        ),
        tags: vec!["8.4", "8.2"],
        numbers: vec![
            Number::new(
                t!("lesson8-figures-black-edges-6"),
                t!("lesson8-figures-black-edges-7", px = format!("{:?}", px), k = k),
            ),
            Number::new(t!("lesson8-figures-black-edges-8"), format!("{bad:.3}")),
            Number::new(t!("lesson8-figures-black-edges-9"), format!("{good:.3}")),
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
