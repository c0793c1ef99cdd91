//! Texture lookup: u left to right, v bottom to top; out-of-range uv is clamped. Nearest and
//! bilinear (texel centres at +0.5, clamp to edge).

use std::path::Path;

use glam::{Vec2, Vec4};

use crate::error::{Result, TutorError};
use crate::raster::coverage::floor;
use crate::stages::{Reference, Stages};

/// An RGBA texture of linear floats in [0, 1], rows top-down as the image stores them.
#[derive(Clone, Debug)]
pub struct Texture {
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    /// Texels, row 0 at the top.
    pub texels: Vec<Vec4>,
}

/// What a lookup reads at an index outside the texture: magenta, a colour no lesson texture has.
pub const OUT_OF_RANGE: Vec4 = Vec4::new(1.0, 0.0, 1.0, 1.0);

/// (5.1), (5.2) The texel (column, row) of a `width`×`height` texture that holds (u, v), row 0
/// at the top: u and v clamped to [0, 1], column `floor(u·W)`, row `floor((1 − v)·H)`, each
/// at most W − 1 and H − 1.
#[inline]
pub fn texel_index(uv: Vec2, width: u32, height: u32) -> (u32, u32) {
    // (5.1) u and v clamped to [0, 1]
    let u = uv.x.clamp(0.0, 1.0);
    let v = uv.y.clamp(0.0, 1.0);
    // (5.2) v runs bottom to top, image rows top to bottom.
    // (`floor` gives `f32::floor`'s integer without a call into the C library.)
    let col = floor(u * width as f32);
    let row = floor((1.0 - v) * height as f32);
    (col.min(width as i64 - 1).max(0) as u32, row.min(height as i64 - 1).max(0) as u32)
}

/// One nearest-texel read: where it looked, the texel (column, row; row 0 at the top) and what
/// it holds ([`OUT_OF_RANGE`] for an index outside the texture).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexelRead {
    /// The texture coordinates looked up.
    pub uv: Vec2,
    /// The texel index the lookup's [`Stages::texel_index`] gave.
    pub index: (u32, u32),
    /// The texel's RGBA.
    pub value: Vec4,
}

/// How a texture is filtered.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Filter {
    /// The texel the point falls in.
    Nearest,
    /// The four nearest texel centres, weighted.
    Bilinear,
}

impl Texture {
    /// Loads an image file (PNG, JPEG, …).
    #[cfg(feature = "native")]
    pub fn load(path: &Path) -> Result<Texture> {
        let bytes =
            std::fs::read(path).map_err(|cause| TutorError::Read { path: path.to_path_buf(), cause })?;
        Texture::from_bytes(path, &bytes)
    }

    /// Decodes image `bytes` in memory (as if read from `path`, which only names it in errors).
    /// An image of more texels than the budget ([`crate::budget::MAX_TEXELS`]) is refused from
    /// its header, before it is decoded.
    pub fn from_bytes(path: &Path, bytes: &[u8]) -> Result<Texture> {
        Ok(Texture::from_image(&decode_within_budget(path, bytes)?.to_rgba8()))
    }

    /// Converts an 8-bit RGBA image.
    pub fn from_image(img: &image::RgbaImage) -> Texture {
        let texels = img.pixels().map(|p| Vec4::from_array(p.0.map(|c| c as f32 / 255.0))).collect();
        Texture { width: img.width(), height: img.height(), texels }
    }

    /// The texel at column `i`, row `j` (row 0 at the top), clamped to the image.
    #[inline]
    pub fn texel(&self, i: i64, j: i64) -> Vec4 {
        let i = i.clamp(0, self.width as i64 - 1) as usize;
        let j = j.clamp(0, self.height as i64 - 1) as usize;
        self.texels[j * self.width as usize + i]
    }

    /// (5.1) The texel that holds (u, v): column `floor(u·W)`, row `floor((1 − v)·H)`, with u
    /// and v clamped to [0, 1] and the index clamped to the image.
    pub fn texel_index(&self, uv: Vec2) -> (i64, i64) {
        let (col, row) = texel_index(uv, self.width, self.height);
        (col as i64, row as i64)
    }

    /// Nearest-texel lookup.
    pub fn nearest(&self, uv: Vec2) -> Vec4 {
        self.nearest_with(&Reference, uv)
    }

    /// Nearest-texel lookup through the [`Stages::texel_index`] of `stages`. An index outside
    /// the texture (a learner's, say) reads magenta, [`OUT_OF_RANGE`], instead of a texel.
    #[inline]
    pub fn nearest_with<S: Stages + ?Sized>(&self, stages: &S, uv: Vec2) -> Vec4 {
        self.nearest_seen(stages, uv, |_| {})
    }

    /// [`Texture::nearest_with`], telling `seen` which texel it read (for `tutor trace`).
    #[inline]
    pub fn nearest_seen<S: Stages + ?Sized>(
        &self,
        stages: &S,
        uv: Vec2,
        mut seen: impl FnMut(&TexelRead),
    ) -> Vec4 {
        let (i, j) = stages.texel_index(uv, self.width, self.height);
        let value = if i >= self.width || j >= self.height {
            OUT_OF_RANGE
        } else {
            self.texels[j as usize * self.width as usize + i as usize]
        };
        seen(&TexelRead { uv, index: (i, j), value });
        value
    }

    /// (5.3) Bilinear lookup: texel centres at +0.5, clamped to the edge.
    pub fn bilinear(&self, uv: Vec2) -> Vec4 {
        let (w, s, t) = self.bilinear_weights(uv);
        let (i, j) = (w.0, w.1);
        let a = self.texel(i, j).lerp(self.texel(i + 1, j), s);
        let b = self.texel(i, j + 1).lerp(self.texel(i + 1, j + 1), s);
        a.lerp(b, t)
    }

    /// The top-left texel (column, row) of the 2×2 block a bilinear lookup reads, and the
    /// weights `s` (toward column + 1) and `t` (toward row + 1).
    pub fn bilinear_weights(&self, uv: Vec2) -> ((i64, i64), f32, f32) {
        // Clamped with max and min, which read NaN as 0: a NaN weight would make the lookup NaN.
        let u = uv.x.max(0.0).min(1.0);
        let v = uv.y.max(0.0).min(1.0);
        let x = u * self.width as f32 - 0.5;
        let y = (1.0 - v) * self.height as f32 - 0.5;
        let (x0, y0) = (x.floor(), y.floor());
        ((x0 as i64, y0 as i64), x - x0, y - y0)
    }

    /// Looks up with `filter`.
    pub fn sample(&self, uv: Vec2, filter: Filter) -> Vec4 {
        match filter {
            Filter::Nearest => self.nearest(uv),
            Filter::Bilinear => self.bilinear(uv),
        }
    }
}

/// Decodes image `bytes` (named `path` in errors), refusing from the header alone an image of
/// more texels than the budget, and telling the decoder the same limit for what it allocates.
pub fn decode_within_budget(path: &Path, bytes: &[u8]) -> Result<image::DynamicImage> {
    let image_err =
        |e: image::ImageError| TutorError::Image { path: path.to_path_buf(), what: e.to_string() };
    let reader = || {
        image::ImageReader::new(std::io::Cursor::new(bytes))
            .with_guessed_format()
            .map_err(|e| TutorError::Read { path: path.to_path_buf(), cause: e })
    };
    let (width, height) = reader()?.into_dimensions().map_err(image_err)?;
    if width == 0 || height == 0 {
        return Err(TutorError::Image {
            path: path.to_path_buf(),
            what: format!("it is {width}x{height}, with no pixels to read"),
        });
    }
    crate::budget::check_texels(path, width, height)?;
    let mut limits = image::Limits::default();
    // RGBA at 16 bits a channel, and as much again for the decoder's working copies.
    limits.max_alloc = Some(crate::budget::MAX_TEXELS * 16);
    let mut reader = reader()?;
    reader.limits(limits);
    reader.decode().map_err(image_err)
}
