//! One framebuffer type: colour, depth and the winning triangle per pixel, addressed in screen
//! pixels (x right, y up). Converting to an image flips rows in one place, [`crate::image_row_of_pixel`].
//!
//! The colour is stored as a [`Colour`]: linear floats ([`Framebuffer`], what the lessons read
//! back) or the 8-bit value the image gets ([`Rgb8Framebuffer`], what `tutor render` writes:
//! 3 bytes a pixel instead of 12, the same bytes in the PNG).

use glam::Vec3;

use crate::viewport::image_row_of_pixel;

/// The colour of a pixel nothing was drawn on: black, as in the course.
pub const CLEAR_COLOUR: Vec3 = Vec3::ZERO;

/// How a framebuffer stores the colour the shader hands back.
pub trait Colour: Copy + Send + Sync + 'static {
    /// [`CLEAR_COLOUR`] as stored.
    const CLEAR: Self;
    /// The shader's linear colour `c` as stored.
    fn store(c: Vec3) -> Self;
    /// The stored colour as the 8-bit value of the image.
    fn rgb8(self) -> [u8; 3];
}

impl Colour for Vec3 {
    const CLEAR: Vec3 = CLEAR_COLOUR;
    #[inline(always)]
    fn store(c: Vec3) -> Vec3 {
        c
    }
    #[inline]
    fn rgb8(self) -> [u8; 3] {
        to_rgb8(self)
    }
}

/// Quantized as the shader's colour comes: the bytes [`to_rgb8`] would make of it later.
impl Colour for [u8; 3] {
    const CLEAR: [u8; 3] = [0, 0, 0];
    #[inline(always)]
    fn store(c: Vec3) -> [u8; 3] {
        to_rgb8(c)
    }
    #[inline]
    fn rgb8(self) -> [u8; 3] {
        self
    }
}

/// Colour (as `C`: linear floats in [0, 1] by default), depth (NDC z, cleared to +∞) and
/// triangle id (−1 for none).
#[derive(Clone, Debug)]
pub struct Framebuffer<C = Vec3> {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Colour per pixel, row-major from the bottom row up (screen order).
    pub color: Vec<C>,
    /// NDC z of the nearest fragment so far; +∞ where nothing was drawn.
    pub depth: Vec<f32>,
    /// Index of the triangle that won the depth test; −1 where none. (During a draw it also
    /// holds, coded below −1, the piece that is winning the pixel: see [`crate::raster::draw`].)
    pub id: Vec<i32>,
}

/// A framebuffer whose colour is the image's 8-bit RGB: 11 bytes a pixel with depth and id.
pub type Rgb8Framebuffer = Framebuffer<[u8; 3]>;

impl Framebuffer {
    /// A cleared framebuffer: black, depth +∞, id −1.
    pub fn new(width: u32, height: u32) -> Self {
        Framebuffer::blank(width, height)
    }

    /// Fills the colour buffer with `c`.
    pub fn clear_color(&mut self, c: Vec3) {
        self.color.fill(c);
    }

    /// The colour at screen pixel (x, y).
    pub fn get(&self, x: u32, y: u32) -> Vec3 {
        self.color[self.index(x, y)]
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
}

impl<C: Colour> Framebuffer<C> {
    /// A cleared framebuffer of any colour type: black, depth +∞, id −1.
    pub fn blank(width: u32, height: u32) -> Self {
        let n = width as usize * height as usize;
        Framebuffer {
            width,
            height,
            color: vec![C::CLEAR; n],
            // (2.6) the depth buffer starts at +∞: any fragment is nearer than nothing.
            depth: vec![f32::INFINITY; n],
            id: vec![-1; n],
        }
    }

    /// [`Framebuffer::blank`] written on `threads` threads, a band each: a large frame's pages
    /// are allocated by the system as they are first written, and the threads take those faults
    /// side by side (a quarter of a 7680×4320 frame's time on one thread).
    pub fn blank_threads(width: u32, height: u32, threads: usize) -> Self {
        // The browser build has no threads to spawn.
        if threads <= 1 || cfg!(target_arch = "wasm32") {
            return Framebuffer::blank(width, height);
        }
        let n = width as usize * height as usize;
        // Zeroed memory comes from the system untouched: the fills below are its first writes.
        let mut fb =
            Framebuffer { width, height, color: vec![C::CLEAR; n], depth: vec![0.0; n], id: vec![0; n] };
        let band = n.div_ceil(threads).max(1);
        let Framebuffer { color, depth, id, .. } = &mut fb;
        std::thread::scope(|s| {
            for ((color, depth), id) in
                color.chunks_mut(band).zip(depth.chunks_mut(band)).zip(id.chunks_mut(band))
            {
                s.spawn(move || {
                    color.fill(C::CLEAR);
                    // (2.6) the depth buffer starts at +∞.
                    depth.fill(f32::INFINITY);
                    id.fill(-1);
                });
            }
        });
        fb
    }

    /// Clears to what [`Framebuffer::blank`] makes (black, depth +∞, id −1) without allocating.
    pub fn clear(&mut self) {
        self.color.fill(C::CLEAR);
        self.depth.fill(f32::INFINITY);
        self.id.fill(-1);
    }

    /// [`Framebuffer::clear`] of the pixels of `rect` only.
    pub fn clear_rect(&mut self, rect: crate::raster::PixelRect) {
        let width = self.width as usize;
        // Only the part inside the frame.
        if rect.x0 >= self.width || rect.y0 >= self.height {
            return;
        }
        let rect = crate::raster::PixelRect {
            x1: rect.x1.min(self.width - 1),
            y1: rect.y1.min(self.height - 1),
            ..rect
        };
        for y in rect.y0..=rect.y1 {
            let row = y as usize * width;
            let span = row + rect.x0 as usize..row + rect.x1 as usize + 1;
            self.color[span.clone()].fill(C::CLEAR);
            self.depth[span.clone()].fill(f32::INFINITY);
            self.id[span].fill(-1);
        }
    }

    /// Index into the buffers of screen pixel (x, y), y counted from the bottom.
    #[inline]
    pub fn index(&self, x: u32, y: u32) -> usize {
        y as usize * self.width as usize + x as usize
    }

    /// Whether a triangle covers screen pixel (x, y).
    pub fn covered(&self, x: u32, y: u32) -> bool {
        self.id[self.index(x, y)] >= 0
    }

    /// Number of covered pixels.
    pub fn covered_count(&self) -> usize {
        self.id.iter().filter(|&&i| i >= 0).count()
    }

    /// The bytes the three buffers hold (their capacity), for the memory budget.
    pub fn heap_bytes(&self) -> usize {
        use std::mem::size_of;
        self.color.capacity() * size_of::<C>()
            + self.depth.capacity() * size_of::<f32>()
            + self.id.capacity() * size_of::<i32>()
    }

    /// The colour buffer as an 8-bit RGB image, rows top-down; colours are clamped and rounded.
    pub fn to_image(&self) -> image::RgbImage {
        image::RgbImage::from_fn(self.width, self.height, |x, row| {
            let y = image_row_of_pixel(row, self.height);
            image::Rgb(self.color[self.index(x, y)].rgb8())
        })
    }
}

impl Rgb8Framebuffer {
    /// The colour buffer as the image [`Framebuffer::to_image`] makes, without a copy: its rows
    /// turned top-down in place. Depth and ids are dropped.
    pub fn into_image(self) -> image::RgbImage {
        let Framebuffer { width, height, mut color, .. } = self;
        let w = width as usize;
        for y in 0..height / 2 {
            let row = image_row_of_pixel(y, height) as usize;
            // Screen row y (below the middle) trades places with its image row.
            let (low, high) = color.split_at_mut(row * w);
            low[y as usize * w..(y as usize + 1) * w].swap_with_slice(&mut high[..w]);
        }
        image::RgbImage::from_raw(width, height, color.into_flattened())
            .expect("width × height pixels of 3 bytes")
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
