//! One framebuffer type: colour, depth and the winning triangle per pixel, addressed in screen
//! pixels (x right, y up). Converting to an image flips rows in one place, [`crate::image_row_of_pixel`].

use glam::Vec3;

use crate::viewport::image_row_of_pixel;

/// The colour of a pixel nothing was drawn on: black, as in the course.
pub const CLEAR_COLOUR: Vec3 = Vec3::ZERO;

/// Colour (linear floats in [0, 1]), depth (NDC z, cleared to +∞) and triangle id (−1 for none).
#[derive(Clone, Debug)]
pub struct Framebuffer {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Colour per pixel, row-major from the bottom row up (screen order).
    pub color: Vec<Vec3>,
    /// NDC z of the nearest fragment so far; +∞ where nothing was drawn.
    pub depth: Vec<f32>,
    /// Index of the triangle that won the depth test; −1 where none.
    pub id: Vec<i32>,
}

impl Framebuffer {
    /// A cleared framebuffer: black, depth +∞, id −1.
    pub fn new(width: u32, height: u32) -> Self {
        let n = width as usize * height as usize;
        Framebuffer {
            width,
            height,
            color: vec![CLEAR_COLOUR; n],
            // (2.6) the depth buffer starts at +∞: any fragment is nearer than nothing.
            depth: vec![f32::INFINITY; n],
            id: vec![-1; n],
        }
    }

    /// Clears to what [`Framebuffer::new`] makes (black, depth +∞, id −1) without allocating.
    pub fn clear(&mut self) {
        self.color.fill(CLEAR_COLOUR);
        self.depth.fill(f32::INFINITY);
        self.id.fill(-1);
    }

    /// Index into the buffers of screen pixel (x, y), y counted from the bottom.
    #[inline]
    pub fn index(&self, x: u32, y: u32) -> usize {
        y as usize * self.width as usize + x as usize
    }

    /// Fills the colour buffer with `c`.
    pub fn clear_color(&mut self, c: Vec3) {
        self.color.fill(c);
    }

    /// The colour at screen pixel (x, y).
    pub fn get(&self, x: u32, y: u32) -> Vec3 {
        self.color[self.index(x, y)]
    }

    /// Whether a triangle covers screen pixel (x, y).
    pub fn covered(&self, x: u32, y: u32) -> bool {
        self.id[self.index(x, y)] >= 0
    }

    /// Number of covered pixels.
    pub fn covered_count(&self) -> usize {
        self.id.iter().filter(|&&i| i >= 0).count()
    }

    /// The colour buffer as 8-bit RGBA bytes (alpha 255) into `out`, rows top-down as
    /// [`Framebuffer::to_image`] writes them: what a browser's canvas takes.
    pub fn write_rgba(&self, out: &mut Vec<u8>) {
        let width = self.width as usize;
        out.clear();
        out.resize(width * self.height as usize * 4, 255);
        for (row, line) in out.chunks_exact_mut(width * 4).enumerate() {
            let y = image_row_of_pixel(row as u32, self.height) as usize;
            for (rgba, &c) in line.chunks_exact_mut(4).zip(&self.color[y * width..(y + 1) * width]) {
                rgba[..3].copy_from_slice(&to_rgb8(c));
            }
        }
    }

    /// The colour buffer as an 8-bit RGB image, rows top-down; colours are clamped and rounded.
    pub fn to_image(&self) -> image::RgbImage {
        buffer_to_image(self.width, self.height, |x, y| self.get(x, y))
    }
}

/// Quantizes a linear colour in [0, 1] to 8 bits, clamping and rounding to nearest.
#[inline]
pub fn to_rgb8(c: Vec3) -> [u8; 3] {
    let q = |v: f32| (v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
    [q(c.x), q(c.y), q(c.z)]
}

/// Builds a top-down RGB image from a function of screen pixels (x, y up).
pub fn buffer_to_image(width: u32, height: u32, f: impl Fn(u32, u32) -> Vec3) -> image::RgbImage {
    image::RgbImage::from_fn(width, height, |x, row| {
        image::Rgb(to_rgb8(f(x, image_row_of_pixel(row, height))))
    })
}
