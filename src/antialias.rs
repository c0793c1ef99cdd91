//! Antialiasing by supersampling: several coverage samples per pixel, each with its own depth,
//! resolved to one colour per pixel by their mean (8.2).
//!
//! Each sample s of a [`Pattern`] sits at (i + s_x, j + s_y) in pixel (i, j). The shared
//! rasterizer samples at pixel centres, so sample s is one [`crate::raster::draw_capture`] of
//! the scene shifted by (0.5 − s_x, 0.5 − s_y) pixels (8.1): the centre of the shifted pixel is
//! the sample of the unshifted one. Each of those draws has its own depth buffer, so coverage
//! and depth are per sample (8.4), as the course's Assignment 2 asks. The passes keep what the
//! shader needs ([`SampleHit`]); [`SampleBuffers::resolve`] then shades either every sample
//! (SSAA) or once per pixel and triangle (MSAA, (8.3)).
//!
//! ```
//! use glam::{Vec3, Vec4};
//! use tutor::antialias::{draw_samples, Pattern, Resolve};
//! use tutor::raster::{ClipVertex, RasterSettings};
//! use tutor::Varyings;
//!
//! // The left 0.3 of a 1×1 image is covered: x_ndc < −0.4 (an edge at screen x = 0.3).
//! let v = |x: f32, y: f32| ClipVertex { p_clip: Vec4::new(x, y, 0.0, 1.0), varyings: Varyings::default() };
//! let tri = [v(-5.0, -5.0), v(-0.4, -5.0), v(-0.4, 5.0)];
//! let settings = RasterSettings::default();
//! let samples = draw_samples(&[tri], 1, 1, &Pattern::grid(4), &settings);
//! // Samples at x = 0.125, 0.375, …: one column of four of sixteen is covered.
//! assert_eq!(samples.covered(0, 0), 4);
//! let image = samples.resolve(Resolve::Ssaa, Vec3::ZERO, |_| Vec3::ONE);
//! assert!((image.colour(0, 0).x - 0.25).abs() < 1e-6);
//! ```

use glam::{Vec2, Vec3, Vec4};

use crate::framebuffer::Framebuffer;
use crate::raster::{draw_capture, ClipVertex, DrawStats, PixelMap, RasterSettings};
use crate::stages::Reference;
use crate::varyings::Varyings;

/// Where the samples of a pixel sit, as offsets in [0, 1)² from its bottom-left corner
/// (screen, y up).
#[derive(Clone, Debug, PartialEq)]
pub struct Pattern {
    /// Its name, for captions.
    pub name: String,
    /// The sample offsets.
    pub samples: Vec<Vec2>,
}

impl Pattern {
    /// One sample at the pixel centre: no antialiasing.
    pub fn centre() -> Pattern {
        Pattern { name: crate::t!("pattern-centre"), samples: vec![Vec2::splat(0.5)] }
    }

    /// An ordered n×n grid: offsets ((a + ½)/n, (b + ½)/n), the course's Assignment 2 with n = 2.
    pub fn grid(n: u32) -> Pattern {
        let n = n.max(1);
        let k = n as f32;
        let samples = (0..n)
            .flat_map(|b| (0..n).map(move |a| Vec2::new((a as f32 + 0.5) / k, (b as f32 + 0.5) / k)))
            .collect();
        Pattern { name: crate::t!("pattern-grid", n = n), samples }
    }

    /// Direct3D's standard 4× pattern, a rotated grid: offsets (−2, −6), (6, −2), (−6, 2), (2, 6)
    /// sixteenths of a pixel from the centre, y down as Direct3D writes them. Every sample has a
    /// row and a column of its own, so a near-horizontal or near-vertical edge gets 5 levels.
    pub fn rotated_grid() -> Pattern {
        let d3d = [(-2.0, -6.0), (6.0, -2.0), (-6.0, 2.0), (2.0, 6.0)];
        // y down in Direct3D, y up on tutor's screen.
        let samples = d3d.iter().map(|&(x, y)| Vec2::new(0.5 + x / 16.0, 0.5 - y / 16.0)).collect();
        Pattern { name: crate::t!("pattern-rotated"), samples }
    }

    /// The number of samples N.
    pub fn len(&self) -> usize {
        self.samples.len()
    }

    /// Whether it has no samples.
    pub fn is_empty(&self) -> bool {
        self.samples.is_empty()
    }
}

/// What one sample's pass kept: the triangle that won the sample's depth test and its
/// interpolated attributes there.
#[derive(Clone, Copy, Debug)]
pub struct SampleHit {
    /// The index of the triangle in the draw.
    pub triangle: usize,
    /// Its NDC depth at the sample (the depth that was tested).
    pub z_ndc: f32,
    /// The attributes interpolated at the sample.
    pub varyings: Varyings,
}

/// The per-sample buffers of a draw: one map of [`SampleHit`]s per sample of the pattern.
#[derive(Clone, Debug)]
pub struct SampleBuffers {
    /// The pattern drawn.
    pub pattern: Pattern,
    /// One map per sample, in the pattern's order.
    pub hits: Vec<PixelMap<SampleHit>>,
    /// The draws' counts, summed over the samples.
    pub stats: DrawStats,
}

/// The clip-space vertex moved by `shift` pixels on a `width`×`height` screen.
fn shifted(v: ClipVertex, shift: Vec2, width: u32, height: u32) -> ClipVertex {
    // A screen shift of δ pixels is 2δ/W in NDC, so δ·2w/W in clip space (before the divide).
    let ndc = Vec2::new(2.0 * shift.x / width as f32, 2.0 * shift.y / height as f32);
    let p = v.p_clip;
    ClipVertex { p_clip: Vec4::new(p.x + ndc.x * p.w, p.y + ndc.y * p.w, p.z, p.w), varyings: v.varyings }
}

/// Draws `triangles` once per sample of `pattern` through the shared rasterizer, keeping the
/// winner of every sample's depth test.
pub fn draw_samples(
    triangles: &[[ClipVertex; 3]],
    width: u32,
    height: u32,
    pattern: &Pattern,
    settings: &RasterSettings,
) -> SampleBuffers {
    let mut stats = DrawStats::default();
    let hits = pattern
        .samples
        .iter()
        .map(|&s| {
            // (8.1) sample s of pixel (i, j) is at (i + s_x, j + s_y): shift the scene by
            // (0.5 − s_x, 0.5 − s_y) pixels and the pixel centre lands on it
            let shift = Vec2::splat(0.5) - s;
            let moved = triangles.iter().map(|t| t.map(|v| shifted(v, shift, width, height)));
            let mut fb = Framebuffer::new(width, height);
            // (8.4) a depth buffer per sample: each pass has its own framebuffer
            let (pass, kept) = draw_capture(&Reference, &mut fb, moved, settings, |frag| {
                let hit = SampleHit { triangle: frag.triangle, z_ndc: frag.z_ndc, varyings: frag.varyings };
                (Vec3::ZERO, Some(hit))
            });
            add_stats(&mut stats, &pass);
            kept
        })
        .collect();
    SampleBuffers { pattern: pattern.clone(), hits, stats }
}

fn add_stats(sum: &mut DrawStats, d: &DrawStats) {
    sum.triangles += d.triangles;
    sum.clipped += d.clipped;
    sum.non_finite += d.non_finite;
    sum.behind_near += d.behind_near;
    sum.beyond_far += d.beyond_far;
    sum.outside += d.outside;
    sum.degenerate += d.degenerate;
    sum.culled += d.culled;
    sum.fragments += d.fragments;
    sum.shaded += d.shaded;
}

/// How the samples become colours.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Resolve {
    /// Supersampling: the shader runs at every covered sample.
    Ssaa,
    /// Multisampling: the shader runs once per pixel and triangle; its colour goes to every
    /// sample of the pixel that the triangle won (8.3).
    Msaa,
}

/// A resolved image: one colour per pixel, and how many times the shader ran at each.
#[derive(Clone, Debug)]
pub struct Resolved {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Colours, screen rows bottom first (as [`Framebuffer`]).
    pub colours: Vec<Vec3>,
    /// Shader runs per pixel.
    pub shades: Vec<u32>,
}

impl Resolved {
    /// The colour of pixel (x, y), y up.
    pub fn colour(&self, x: u32, y: u32) -> Vec3 {
        self.colours[(y * self.width + x) as usize]
    }

    /// Shader runs at pixel (x, y).
    pub fn shades_at(&self, x: u32, y: u32) -> u32 {
        self.shades[(y * self.width + x) as usize]
    }

    /// Shader runs in all.
    pub fn total_shades(&self) -> u64 {
        self.shades.iter().map(|&s| s as u64).sum()
    }

    /// An 8-bit image (rows top-down).
    pub fn to_image(&self) -> image::RgbImage {
        crate::framebuffer::buffer_to_image(self.width, self.height, |x, y| self.colour(x, y))
    }
}

impl SampleBuffers {
    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.hits.first().map_or(0, |h| h.width())
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.hits.first().map_or(0, |h| h.height())
    }

    /// The number of samples of pixel (x, y) that some triangle covers.
    pub fn covered(&self, x: u32, y: u32) -> usize {
        self.hits.iter().filter(|h| h.at(x, y).is_some()).count()
    }

    /// The hits of pixel (x, y), one per sample (`None` where nothing covers it).
    pub fn at(&self, x: u32, y: u32) -> Vec<Option<&SampleHit>> {
        self.hits.iter().map(|h| h.at(x, y)).collect()
    }

    /// The image by `mode`: `shade` gives a sample's colour, `background` is the colour of
    /// samples no triangle covers.
    pub fn resolve(
        &self,
        mode: Resolve,
        background: Vec3,
        mut shade: impl FnMut(&SampleHit) -> Vec3,
    ) -> Resolved {
        let (w, h) = (self.width(), self.height());
        let n = self.pattern.len().max(1) as f32;
        let mut colours = Vec::with_capacity((w * h) as usize);
        let mut shades = Vec::with_capacity((w * h) as usize);
        for y in 0..h {
            for x in 0..w {
                let hits = self.at(x, y);
                let mut runs = 0u32;
                let samples: Vec<Vec3> = match mode {
                    Resolve::Ssaa => hits
                        .iter()
                        .map(|hit| match hit {
                            Some(hit) => {
                                runs += 1;
                                shade(hit)
                            }
                            None => background,
                        })
                        .collect(),
                    Resolve::Msaa => {
                        // (8.3) one shade per triangle in the pixel, at the first of its samples,
                        // copied to every sample it covers
                        let mut done: Vec<(usize, Vec3)> = Vec::new();
                        hits.iter()
                            .map(|hit| match hit {
                                Some(hit) => match done.iter().find(|(t, _)| *t == hit.triangle) {
                                    Some(&(_, c)) => c,
                                    None => {
                                        runs += 1;
                                        let c = shade(hit);
                                        done.push((hit.triangle, c));
                                        c
                                    }
                                },
                                None => background,
                            })
                            .collect()
                    }
                };
                // (8.2) the pixel's colour is the mean of its N samples: a box filter
                let c = samples.iter().fold(Vec3::ZERO, |a, &b| a + b) / n;
                colours.push(c);
                shades.push(runs);
            }
        }
        Resolved { width: w, height: h, colours, shades }
    }
}
