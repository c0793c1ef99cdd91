//! THE MISTAKE, for the black-edge figure and its checkpoint only: supersampling with one depth
//! value per pixel, as many first attempts at the course's Assignment 2 do. Each triangle is
//! drawn with the shared sampler on its own, its covered fraction k/N of a pixel becomes the
//! pixel's colour `k/N · colour` and its depth the pixel's depth. Where the front triangle's
//! edge crosses the back one, the back triangle then fails the per-pixel depth test (or is
//! overwritten), and the uncovered (N − k)/N of the pixel stays black: a dark seam. The right
//! way keeps a colour and a depth per sample (8.4) and averages at the end (8.2).

use glam::Vec3;

use crate::antialias::{draw_samples, Pattern, Resolved};
use crate::raster::{ClipVertex, RasterSettings};
use crate::stages::{Reference, Stages};

/// The scene `triangles` at `size` with one depth and one colour per pixel, coloured by `colour`
/// of each triangle's index.
pub fn per_pixel_depth(
    triangles: &[[ClipVertex; 3]],
    size: (u32, u32),
    pattern: &Pattern,
    colour: impl Fn(usize) -> Vec3,
) -> Resolved {
    let (w, h) = size;
    let n = pattern.len() as f32;
    let mut depth = vec![f32::INFINITY; (w * h) as usize];
    let mut colours = vec![Vec3::ZERO; (w * h) as usize];
    for (t, tri) in triangles.iter().enumerate() {
        let alone = draw_samples(std::slice::from_ref(tri), w, h, pattern, &RasterSettings::default());
        for y in 0..h {
            for x in 0..w {
                let hits: Vec<_> = alone.at(x, y).into_iter().flatten().collect();
                let Some(first) = hits.first() else { continue };
                let k = (y * w + x) as usize;
                // Wrong: one depth for the whole pixel, compared once per triangle.
                if Reference.depth_test(first.z_ndc, depth[k]) {
                    depth[k] = first.z_ndc;
                    // Wrong: the uncovered part of the pixel is taken as black.
                    colours[k] = colour(t) * hits.len() as f32 / n;
                }
            }
        }
    }
    Resolved { width: w, height: h, colours, shades: vec![0; (w * h) as usize] }
}
