//! Comparing two images: the share of pixels within a tolerance, PSNR, and a diff heat map.

use glam::Vec3;

/// How two images compare.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Comparison {
    /// Pixels compared (the reference's covered, i.e. non-black, pixels).
    pub compared: usize,
    /// Of those, the share within the tolerance on every channel.
    pub share_within: f64,
    /// Peak signal-to-noise ratio over the whole image, in dB (∞ when equal).
    pub psnr: f64,
    /// The row shift applied to `actual` (actual row r compared with reference row r + shift).
    pub row_shift: i32,
}

/// Compares `actual` with `reference` over the reference's non-black pixels, with `actual`'s
/// rows shifted by `row_shift` (reference row r against actual row r − row_shift).
pub fn compare_shifted(
    reference: &image::RgbImage,
    actual: &image::RgbImage,
    tol: u8,
    row_shift: i32,
) -> Comparison {
    let (w, h) = reference.dimensions();
    let (mut compared, mut within, mut sq) = (0usize, 0usize, 0f64);
    for y in 0..h {
        let ay = y as i64 - row_shift as i64;
        for x in 0..w {
            let r = reference.get_pixel(x, y).0;
            let a = if ay >= 0 && (ay as u32) < actual.height() && x < actual.width() {
                actual.get_pixel(x, ay as u32).0
            } else {
                [0, 0, 0]
            };
            let d = (0..3).map(|k| (r[k] as i32 - a[k] as i32).unsigned_abs()).max().unwrap();
            sq += (0..3).map(|k| ((r[k] as f64) - (a[k] as f64)).powi(2)).sum::<f64>();
            if r != [0, 0, 0] {
                compared += 1;
                within += (d <= tol as u32) as usize;
            }
        }
    }
    let mse = sq / (w as f64 * h as f64 * 3.0);
    let psnr = if mse == 0.0 { f64::INFINITY } else { 10.0 * (255.0f64 * 255.0 / mse).log10() };
    Comparison { compared, share_within: within as f64 / compared.max(1) as f64, psnr, row_shift }
}

/// The best of the row shifts −1, 0 and +1 (by share within `tol`).
pub fn compare_best_shift(reference: &image::RgbImage, actual: &image::RgbImage, tol: u8) -> Comparison {
    [-1, 0, 1]
        .into_iter()
        .map(|s| compare_shifted(reference, actual, tol, s))
        .max_by(|a, b| a.share_within.total_cmp(&b.share_within))
        .expect("three shifts")
}

/// A heat map of the largest channel difference per pixel (0 → black, 32+ → pale yellow).
pub fn diff_image(a: &image::RgbImage, b: &image::RgbImage) -> image::RgbImage {
    image::RgbImage::from_fn(a.width(), a.height(), |x, y| {
        let p = a.get_pixel(x, y).0;
        let q = if x < b.width() && y < b.height() { b.get_pixel(x, y).0 } else { [0, 0, 0] };
        let d = (0..3).map(|k| (p[k] as i32 - q[k] as i32).unsigned_abs()).max().unwrap();
        let c: Vec3 = crate::figure::colormap(d as f32 / 32.0);
        image::Rgb(crate::framebuffer::to_rgb8(c))
    })
}
