//! Mipmaps, for minification: when a pixel covers many texels, one texel (nearest) or four
//! (bilinear) stand for all of them and the picture aliases. A mipmap keeps the texture at
//! ever smaller sizes, each texel the average of 2×2 texels of the level below (5.5); a pixel
//! reads the level whose texels are about its own size, found from how fast uv changes from
//! one pixel to the next (5.6), (5.7), blending the two nearest levels (5.8, trilinear).
//!
//! The shader of one pixel does not see its neighbours, so the derivatives are taken after
//! the draw, from the uv that [`crate::raster::draw_capture`] keeps per pixel
//! ([`uv_derivatives`]); a GPU gets them by shading pixels in 2×2 blocks.
//!
//! ```
//! use glam::{Vec2, Vec4};
//! use tutor::mipmap::Mipmap;
//! use tutor::Texture;
//!
//! // A 4×4 texture: level 1 is 2×2, level 2 one texel, the mean of all sixteen.
//! let texels = (0..16).map(|k| Vec4::splat(k as f32 / 15.0)).collect();
//! let mip = Mipmap::new(&Texture { width: 4, height: 4, texels });
//! assert_eq!(mip.levels.len(), 3);
//! assert!((mip.levels[2].texels[0].x - 0.5).abs() < 1e-6);
//! // A pixel whose uv steps by one texel of level 1 per pixel reads level 1.
//! assert!((mip.level_of(Vec2::new(0.5, 0.0), Vec2::new(0.0, 0.5)) - 1.0).abs() < 1e-6);
//! ```

use glam::{Vec2, Vec4};

use crate::raster::PixelMap;
use crate::texture::Texture;

/// A texture and its smaller copies: level 0 is the texture, level k + 1 half of level k on a
/// side (rounded down, at least 1), down to one texel.
#[derive(Clone, Debug)]
pub struct Mipmap {
    /// The levels, largest first.
    pub levels: Vec<Texture>,
}

impl Mipmap {
    /// Builds every level of `texture` down to 1×1.
    pub fn new(texture: &Texture) -> Mipmap {
        let mut levels = vec![texture.clone()];
        while let Some(last) = levels.last().filter(|t| t.width > 1 || t.height > 1) {
            levels.push(half(last));
        }
        Mipmap { levels }
    }

    /// The texel size of level 0: (W, H).
    pub fn size(&self) -> Vec2 {
        Vec2::new(self.levels[0].width as f32, self.levels[0].height as f32)
    }

    /// (5.6), (5.7) The level D for a pixel whose uv changes by `duv_dx` one pixel to the right
    /// and by `duv_dy` one pixel up: log2 of the longer footprint side in level-0 texels,
    /// clamped to [0, last level].
    pub fn level_of(&self, duv_dx: Vec2, duv_dy: Vec2) -> f32 {
        let texels = self.size();
        // (5.6) L = max(|∂uv/∂x·(W, H)|, |∂uv/∂y·(W, H)|), the footprint's longer side in texels
        let footprint = (duv_dx * texels).length().max((duv_dy * texels).length());
        // (5.7) D = log2 L, clamped to the levels there are (L < 1 is magnification: level 0)
        footprint.log2().clamp(0.0, (self.levels.len() - 1) as f32)
    }

    /// (5.8) Trilinear filtering: bilinear (5.3) on the two levels around D, blended by its
    /// fraction.
    pub fn trilinear(&self, uv: Vec2, d: f32) -> Vec4 {
        let last = self.levels.len() - 1;
        let d = if d.is_finite() { d.clamp(0.0, last as f32) } else { 0.0 };
        let k = (d.floor() as usize).min(last);
        let t = d - k as f32;
        let below = self.levels[k].bilinear(uv);
        if k == last || t == 0.0 {
            return below;
        }
        // (5.8) c = (1 − t)·bilinear(level ⌊D⌋) + t·bilinear(level ⌊D⌋ + 1), t = D − ⌊D⌋
        below * (1.0 - t) + self.levels[k + 1].bilinear(uv) * t
    }
}

/// (5.5) The next level: each texel the mean of the 2×2 texels it covers in `level`
/// (the last row or column repeated when a side is odd).
fn half(level: &Texture) -> Texture {
    let (w, h) = ((level.width / 2).max(1), (level.height / 2).max(1));
    let mut texels = Vec::with_capacity((w * h) as usize);
    for j in 0..h as i64 {
        for i in 0..w as i64 {
            // (5.5) c_{k+1}(i, j) = ¼·Σ c_k(2i + a, 2j + b), a, b ∈ {0, 1}
            let sum = level.texel(2 * i, 2 * j)
                + level.texel(2 * i + 1, 2 * j)
                + level.texel(2 * i, 2 * j + 1)
                + level.texel(2 * i + 1, 2 * j + 1);
            texels.push(sum / 4.0);
        }
    }
    Texture { width: w, height: h, texels }
}

/// The uv derivatives at every pixel of a map of per-pixel uv, by finite differences with the
/// neighbour to the right (or, at the map's edge or the surface's, to the left) and the one above
/// (or below): (∂uv/∂x, ∂uv/∂y) in uv per pixel.
pub fn uv_derivatives(uv: &PixelMap<Vec2>) -> PixelMap<(Vec2, Vec2)> {
    let (w, h) = (uv.width(), uv.height());
    let at = |x: i64, y: i64| {
        if x < 0 || y < 0 || x >= w as i64 || y >= h as i64 {
            None
        } else {
            uv.at(x as u32, y as u32).copied()
        }
    };
    let step = |here: Vec2, ahead: Option<Vec2>, behind: Option<Vec2>| match (ahead, behind) {
        (Some(a), _) => a - here,
        (None, Some(b)) => here - b,
        (None, None) => Vec2::ZERO,
    };
    PixelMap::from_fn(w, h, |x, y| {
        let here = *uv.at(x, y)?;
        let (x, y) = (x as i64, y as i64);
        Some((step(here, at(x + 1, y), at(x - 1, y)), step(here, at(x, y + 1), at(x, y - 1))))
    })
}

/// How a minified texture is read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Minify {
    /// Level 0, the texel the point falls in (5.1): one texel stands for the whole footprint.
    Nearest,
    /// Level 0, bilinear (5.3): four texels stand for it.
    Bilinear,
    /// Trilinear mipmapping (5.8) at the level D of (5.7).
    Trilinear,
}

/// What the texture pass found at one pixel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MipSample {
    /// The filtered colour.
    pub colour: Vec4,
    /// The level D of (5.7) at the pixel (whatever the filter; only trilinear reads it).
    pub level: f32,
}

impl Mipmap {
    /// The texture pass after a draw that kept each pixel's uv: the level D from the uv
    /// derivatives ([`uv_derivatives`]) and the colour read by `minify`, at every pixel that
    /// has a uv.
    pub fn texture_pass(&self, uv: &PixelMap<Vec2>, minify: Minify) -> PixelMap<MipSample> {
        let derivatives = uv_derivatives(uv);
        PixelMap::from_fn(uv.width(), uv.height(), |x, y| {
            let uv = *uv.at(x, y)?;
            let (duv_dx, duv_dy) = *derivatives.at(x, y)?;
            let level = self.level_of(duv_dx, duv_dy);
            let colour = match minify {
                Minify::Nearest => self.levels[0].nearest(uv),
                Minify::Bilinear => self.levels[0].bilinear(uv),
                Minify::Trilinear => self.trilinear(uv, level),
            };
            Some(MipSample { colour, level })
        })
    }
}
