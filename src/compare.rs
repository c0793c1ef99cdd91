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
        let c: Vec3 = colormap(d as f32 / 32.0);
        image::Rgb(crate::framebuffer::to_rgb8(c))
    })
}

/// Every number `tutor diff` reports about two images of the same size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiffStats {
    /// All pixels.
    pub pixels: usize,
    /// The share of all pixels within the tolerance on every channel.
    pub share_within_all: f64,
    /// The pixels that are non-black in `a` (the course's reference images have black
    /// backgrounds, so these are the covered ones).
    pub covered: usize,
    /// The share of the `covered` pixels within the tolerance on every channel (0 when none).
    pub share_within_covered: f64,
    /// The largest difference on any channel of any pixel (0–255).
    pub max_diff: u8,
    /// Where it is first reached, (x, y) in image pixels with row 0 at the top.
    pub max_at: (u32, u32),
    /// The mean absolute difference over all pixels and channels (0–255).
    pub mean_abs: f64,
    /// Peak signal-to-noise ratio over all pixels and channels, in dB (∞ when equal).
    pub psnr: f64,
}

/// Compares `a` with `b` pixel by pixel; a pixel of `a` outside `b` is compared with black.
pub fn diff_stats(a: &image::RgbImage, b: &image::RgbImage, tol: u8) -> DiffStats {
    let (w, h) = a.dimensions();
    let (mut covered, mut within_all, mut within_covered) = (0usize, 0usize, 0usize);
    let (mut sq, mut abs, mut max_diff, mut max_at) = (0f64, 0f64, 0u8, (0, 0));
    for (x, y, p) in a.enumerate_pixels() {
        let p = p.0;
        let q = if x < b.width() && y < b.height() { b.get_pixel(x, y).0 } else { [0, 0, 0] };
        let d = [0, 1, 2].map(|k| p[k].abs_diff(q[k]));
        let worst = d.into_iter().max().unwrap();
        sq += d.iter().map(|&c| (c as f64).powi(2)).sum::<f64>();
        abs += d.iter().map(|&c| c as f64).sum::<f64>();
        if worst > max_diff {
            (max_diff, max_at) = (worst, (x, y));
        }
        let within = worst <= tol;
        within_all += within as usize;
        if p != [0, 0, 0] {
            covered += 1;
            within_covered += within as usize;
        }
    }
    let pixels = w as usize * h as usize;
    let samples = (pixels * 3).max(1) as f64;
    let mse = sq / samples;
    DiffStats {
        pixels,
        share_within_all: within_all as f64 / pixels.max(1) as f64,
        covered,
        share_within_covered: within_covered as f64 / covered.max(1) as f64,
        max_diff,
        max_at,
        mean_abs: abs / samples,
        psnr: if mse == 0.0 { f64::INFINITY } else { 10.0 * (255.0f64 * 255.0 / mse).log10() },
    }
}

/// `img` with its rows moved down by `row_shift` (row r holds `img`'s row r − row_shift) and
/// black where no row comes in: the image that [`compare_shifted`] compares with.
pub fn shift_rows(img: &image::RgbImage, row_shift: i32) -> image::RgbImage {
    image::RgbImage::from_fn(img.width(), img.height(), |x, y| {
        let from = y as i64 - row_shift as i64;
        if (0..img.height() as i64).contains(&from) {
            *img.get_pixel(x, from as u32)
        } else {
            image::Rgb([0, 0, 0])
        }
    })
}

/// The "inferno"-like colour map: 0 → near black, 0.5 → red, 1 → pale yellow.
pub fn colormap(t: f32) -> Vec3 {
    const STOPS: [[f32; 3]; 6] = [
        [0.00, 0.00, 0.02],
        [0.26, 0.04, 0.41],
        [0.58, 0.15, 0.40],
        [0.87, 0.32, 0.23],
        [0.98, 0.65, 0.04],
        [0.99, 1.00, 0.64],
    ];
    let t = if t.is_finite() { t.clamp(0.0, 1.0) } else { 0.0 } * (STOPS.len() - 1) as f32;
    let k = (t.floor() as usize).min(STOPS.len() - 2);
    Vec3::from(STOPS[k]).lerp(Vec3::from(STOPS[k + 1]), t - k as f32)
}
