//! `tutor diff A.png B.png`: how far apart two images are (PSNR, the share of pixels within a
//! tolerance, the largest difference and where), and a heat map of where they differ.
//!
//! A plays the reference: "covered" pixels are A's non-black ones, as in the course's reference
//! images, whose background is black. Nothing is written unless every number could be computed.

use std::path::{Path, PathBuf};

use anyhow::{anyhow, bail};

use crate::compare::{compare_best_shift, compare_shifted, diff_image, diff_stats, shift_rows, DiffStats};
use crate::figure::{panels, with_colorbar, Panel};
use crate::report::{png_bytes, write_atomic};

/// The heat map's colour scale ends here: a channel difference of 32/255 or more is pale yellow.
pub const HEAT_MAX: f32 = 32.0;

/// Images smaller than this (on their longer side) are enlarged by a whole factor in the heat
/// map, so that single pixels can be seen and the caption fits.
const SMALL: u32 = 512;

/// The arguments of `tutor diff`.
#[derive(Clone, Debug, clap::Args)]
pub struct DiffArgs {
    /// The first image (PNG or JPEG), the reference: its non-black pixels are the covered ones.
    #[arg(value_name = "A.png")]
    pub a: PathBuf,
    /// The second image, of the same size.
    #[arg(value_name = "B.png")]
    pub b: PathBuf,
    /// A pixel is within the tolerance when no channel differs by more than N (0–255).
    #[arg(long, value_name = "N", default_value_t = 8)]
    pub tolerance: u8,
    /// The heat map to write [default: A_vs_B_diff.png in the current folder, from the file stems].
    #[arg(short, long, value_name = "DIFF.png")]
    pub out: Option<PathBuf>,
    /// Also compare B moved one row up and one row down, and report the best of the three
    /// (the GAMES101 framework writes its images one row lower).
    #[arg(long)]
    pub shift_rows: bool,
}

/// What `tutor diff` found and wrote.
#[derive(Clone, Debug)]
pub struct DiffReport {
    /// The numbers, B shifted by `row_shift` rows.
    pub stats: DiffStats,
    /// B's row r − `row_shift` was compared with A's row r (0 without `--shift-rows`).
    pub row_shift: i32,
    /// The heat map written.
    pub out: PathBuf,
    /// One line per fact, for the terminal.
    pub lines: Vec<String>,
}

/// The default heat map's name: `A_vs_B_diff.png` from the two file stems, in the current folder.
pub fn default_out(a: &Path, b: &Path) -> PathBuf {
    let stem = |p: &Path| p.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    PathBuf::from(format!("{}_vs_{}_diff.png", stem(a), stem(b)))
}

/// Loads an image as 8-bit RGB (alpha is dropped), with a message that says what to do.
fn load(path: &Path) -> anyhow::Result<image::RgbImage> {
    let bytes = std::fs::read(path)
        .map_err(|e| anyhow!(crate::t!("error-diff-read", path = path.display(), cause = e)))?;
    let img = crate::texture::decode_within_budget(path, &bytes).map_err(|e| match e {
        crate::TutorError::Image { what, .. } => {
            anyhow!(crate::t!("error-diff-not-image", path = path.display(), what = what))
        }
        other => anyhow!(other),
    })?;
    Ok(img.to_rgb8())
}

/// Compares the two images, writes the heat map and returns what to print.
pub fn run(args: &DiffArgs) -> anyhow::Result<DiffReport> {
    let out = args.out.clone().unwrap_or_else(|| default_out(&args.a, &args.b));
    if !out.extension().is_some_and(|e| e.eq_ignore_ascii_case("png")) {
        bail!(crate::t!("error-diff-not-png", suggestion = out.with_extension("png").display()));
    }
    let same_file = |p: &Path| match (p.canonicalize(), out.canonicalize()) {
        (Ok(p), Ok(o)) => p == o,
        _ => false,
    };
    if same_file(&args.a) || same_file(&args.b) {
        bail!(crate::t!("error-diff-same-file", path = out.display()));
    }
    let (a, b) = (load(&args.a)?, load(&args.b)?);
    if a.dimensions() != b.dimensions() {
        bail!(crate::t!(
            "error-diff-sizes",
            a = args.a.display(),
            aw = a.width(),
            ah = a.height(),
            b = args.b.display(),
            bw = b.width(),
            bh = b.height()
        ));
    }
    let tol = args.tolerance;
    let mut lines = vec![
        format!("A             {}  {}x{}", args.a.display(), a.width(), a.height()),
        format!("B             {}  {}x{}", args.b.display(), b.width(), b.height()),
    ];
    let row_shift = if args.shift_rows {
        let shares = [-1, 0, 1].map(|s| compare_shifted(&a, &b, tol, s).share_within);
        let best = compare_best_shift(&a, &b, tol);
        // A tie with no shift keeps no shift.
        let shift = if best.share_within > shares[1] { best.row_shift } else { 0 };
        lines.push(format!(
            "row shift     {} (within {tol} on A's non-black pixels: {} at −1, {} at 0, {} at +1)",
            moved(shift),
            floor_share(shares[0]),
            floor_share(shares[1]),
            floor_share(shares[2])
        ));
        shift
    } else {
        0
    };
    let b = shift_rows(&b, row_shift);
    let s = diff_stats(&a, &b, tol);
    let psnr = if s.psnr.is_infinite() {
        "∞ dB: the images are identical".to_string()
    } else {
        format!("{:.2} dB, over all pixels and channels", s.psnr)
    };
    lines.push(format!("PSNR          {psnr}"));
    let outside = |share: f64, n: usize| n - (share * n as f64).round() as usize;
    lines.push(format!(
        "within {tol:<3}    {} of all {} pixels ({} differ by more than {tol} on some channel)",
        floor_share(s.share_within_all),
        s.pixels,
        outside(s.share_within_all, s.pixels)
    ));
    lines.push(if s.covered > 0 {
        format!(
            "within {tol:<3}    {} of the {} pixels non-black in A ({} do not)",
            floor_share(s.share_within_covered),
            s.covered,
            outside(s.share_within_covered, s.covered)
        )
    } else {
        format!("within {tol:<3}    — A has no non-black pixel")
    });
    lines.push(if s.max_diff == 0 {
        "max diff      0".to_string()
    } else {
        format!("max diff      {} at (x, y) = ({}, {}), row 0 at the top", s.max_diff, s.max_at.0, s.max_at.1)
    });
    lines.push(format!("mean |A − B|  {:.3} per channel (0–255)", s.mean_abs));

    let shifted = match row_shift {
        0 => String::new(),
        s => format!(" moved {} row {}", s.abs(), if s > 0 { "down" } else { "up" }),
    };
    let psnr_short = if s.psnr.is_infinite() { "∞".to_string() } else { format!("{:.1} dB", s.psnr) };
    let scale = enlargement(a.width(), a.height());
    let mut caption = format!(
        "{} vs {}{shifted}{}: PSNR {psnr_short}; within {tol}: {}% of all",
        file_name(&args.a),
        file_name(&args.b),
        if scale > 1 { format!(" (shown ×{scale})") } else { String::new() },
        floor_percent(s.share_within_all)
    );
    if s.covered > 0 {
        caption += &format!(", {}% of A's non-black", floor_percent(s.share_within_covered));
    }
    let figure = heat_map_figure(&a, &b, scale, &caption);
    write_atomic(&out, &png_bytes(&figure))?;
    lines.push(format!(
        "wrote         {} (the largest channel difference per pixel; {HEAT_MAX} and above is pale yellow)",
        out.display()
    ));
    Ok(DiffReport { stats: s, row_shift, out, lines })
}

/// A row shift in words: +1 is B moved one row down (B's row r − 1 against A's row r).
fn moved(shift: i32) -> String {
    match shift {
        0 => "0: B as it is".to_string(),
        s => format!(
            "{s:+}: B moved {} row{} {} (B's row r {} {} against A's row r)",
            s.abs(),
            if s.abs() == 1 { "" } else { "s" },
            if s > 0 { "down" } else { "up" },
            if s > 0 { "−" } else { "+" },
            s.abs()
        ),
    }
}

/// A share with 4 decimals, rounded down, so that only an exact 1 reads 1.0000.
fn floor_share(share: f64) -> String {
    format!("{:.4}", (share * 1e4).floor() / 1e4)
}

/// A share as a percentage with 1 decimal, rounded down.
fn floor_percent(share: f64) -> String {
    format!("{:.1}", (share * 1e3).floor() / 10.0)
}

fn file_name(p: &Path) -> String {
    p.file_name().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| p.display().to_string())
}

/// The whole factor by which the heat map of a `width`×`height` image is enlarged: the largest
/// that keeps its longer side at most 512 px, and 1 for images over 256 px.
pub fn enlargement(width: u32, height: u32) -> u32 {
    (SMALL / width.max(height).max(1)).max(1)
}

/// The heat map of `a` against `b`, enlarged `scale` times (nearest), with its colour bar on
/// the right and `caption` above.
pub fn heat_map_figure(
    a: &image::RgbImage,
    b: &image::RgbImage,
    scale: u32,
    caption: &str,
) -> image::RgbaImage {
    let heat = diff_image(a, b);
    let heat = if scale > 1 {
        image::imageops::resize(
            &heat,
            heat.width() * scale,
            heat.height() * scale,
            image::imageops::FilterType::Nearest,
        )
    } else {
        heat
    };
    let bar = with_colorbar(&heat, (0.0, HEAT_MAX), "max channel |A − B|");
    panels(&[Panel::new(bar, caption)], 1)
}
