//! What a figure needs per pixel, handed back by the draw: [`draw_capture`] runs the shader as
//! [`draw`] does and keeps, beside the colour, one value of the shader's choosing for every
//! pixel it shades, in a [`PixelMap`] addressed like the framebuffer.
//!
//! ```
//! use glam::{Vec3, Vec4};
//! use tutor::raster::{draw_capture, ClipVertex, RasterSettings};
//! use tutor::{Framebuffer, Reference, Varyings};
//!
//! // One triangle over the lower-left half of an 8×8 image, in clip space with w = 1.
//! let corner = |x: f32, y: f32| ClipVertex { p_clip: Vec4::new(x, y, 0.0, 1.0), varyings: Varyings::default() };
//! let tri = [corner(-1.0, -1.0), corner(1.0, -1.0), corner(-1.0, 1.0)];
//! let mut fb = Framebuffer::new(8, 8);
//! let (stats, ids) =
//!     draw_capture(&Reference, &mut fb, [tri], &RasterSettings::default(), |frag| (Vec3::ONE, Some(frag.triangle)));
//! assert_eq!(ids.at(0, 0), Some(&0));
//! assert_eq!(ids.at(7, 7), None);
//! assert_eq!(ids.len(), stats.shaded);
//! ```

use glam::Vec3;

use super::clip::ClipVertex;
use super::draw::{draw, DrawStats, Fragment, RasterSettings};
use crate::framebuffer::{buffer_to_image, Framebuffer};
use crate::stages::Stages;

/// One optional value per pixel of a `width`×`height` image, in screen pixels like
/// [`Framebuffer`] (x right, y up from the bottom row); `None` where nothing was kept.
#[derive(Clone, Debug, PartialEq)]
pub struct PixelMap<T> {
    width: u32,
    height: u32,
    values: Vec<Option<T>>,
}

impl<T> PixelMap<T> {
    /// An empty map: `None` at every pixel.
    pub fn new(width: u32, height: u32) -> PixelMap<T> {
        let n = width as usize * height as usize;
        PixelMap { width, height, values: std::iter::repeat_with(|| None).take(n).collect() }
    }

    /// The map of `f(x, y)` at every screen pixel (x, y).
    pub fn from_fn(width: u32, height: u32, mut f: impl FnMut(u32, u32) -> Option<T>) -> PixelMap<T> {
        let values =
            (0..height).flat_map(|y| (0..width).map(move |x| (x, y))).map(|(x, y)| f(x, y)).collect();
        PixelMap { width, height, values }
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    #[inline]
    fn index(&self, x: u32, y: u32) -> usize {
        assert!(
            x < self.width && y < self.height,
            "pixel ({x}, {y}) outside the {}×{} map",
            self.width,
            self.height
        );
        y as usize * self.width as usize + x as usize
    }

    /// The value at screen pixel (x, y), y counted from the bottom.
    pub fn at(&self, x: u32, y: u32) -> Option<&T> {
        self.values[self.index(x, y)].as_ref()
    }

    /// Sets the value at screen pixel (x, y).
    pub fn set(&mut self, x: u32, y: u32, value: Option<T>) {
        let i = self.index(x, y);
        self.values[i] = value;
    }

    /// Every pixel that holds a value, as (x, y, value), bottom row first, left to right.
    pub fn iter(&self) -> impl Iterator<Item = (u32, u32, &T)> + '_ {
        let w = self.width as usize;
        self.values
            .iter()
            .enumerate()
            .filter_map(move |(i, v)| v.as_ref().map(|v| ((i % w) as u32, (i / w) as u32, v)))
    }

    /// The values alone, in the order of [`PixelMap::iter`].
    pub fn values(&self) -> impl Iterator<Item = &T> + '_ {
        self.values.iter().flatten()
    }

    /// How many pixels hold a value.
    pub fn len(&self) -> usize {
        self.values.iter().filter(|v| v.is_some()).count()
    }

    /// Whether no pixel holds a value.
    pub fn is_empty(&self) -> bool {
        self.values.iter().all(Option::is_none)
    }

    /// The map of `f(value)` over the pixels that hold one.
    pub fn map<U>(&self, mut f: impl FnMut(&T) -> U) -> PixelMap<U> {
        let values = self.values.iter().map(|v| v.as_ref().map(&mut f)).collect();
        PixelMap { width: self.width, height: self.height, values }
    }

    /// An image (rows top-down) of `colour(value)`, `background` where there is none.
    pub fn to_image(&self, background: Vec3, colour: impl Fn(&T) -> Vec3) -> image::RgbImage {
        buffer_to_image(self.width, self.height, |x, y| self.at(x, y).map_or(background, &colour))
    }
}

/// [`draw`] with a capture: `shade` returns the pixel's colour and what to keep there (`None`
/// to keep nothing), and the kept values come back as a map of the framebuffer's size. Since
/// each covered pixel is shaded once, with the fragment that won the depth test, the map
/// holds the visible fragment's value.
pub fn draw_capture<S, I, T>(
    stages: &S,
    fb: &mut Framebuffer,
    triangles: I,
    settings: &RasterSettings,
    mut shade: impl FnMut(&Fragment) -> (Vec3, Option<T>),
) -> (DrawStats, PixelMap<T>)
where
    S: Stages + ?Sized,
    I: IntoIterator<Item = [ClipVertex; 3]>,
{
    let mut kept = PixelMap::new(fb.width, fb.height);
    let stats = draw(stages, fb, triangles, settings, |frag| {
        let (colour, value) = shade(frag);
        kept.set(frag.x, frag.y, value);
        colour
    });
    (stats, kept)
}
