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
use crate::t;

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
    // A line of the report: its label padded to 14 columns (a Chinese character is two), then
    // the value.
    let line = |label: String, value: String| format!("{}{value}", crate::i18n::pad(&label, 14));
    let within = || t!("diff-label-within", tol = tol);
    let mut lines = vec![
        line("A".into(), format!("{}  {}x{}", args.a.display(), a.width(), a.height())),
        line("B".into(), format!("{}  {}x{}", args.b.display(), b.width(), b.height())),
    ];
    let row_shift = if args.shift_rows {
        let shares = [-1, 0, 1].map(|s| compare_shifted(&a, &b, tol, s).share_within);
        let best = compare_best_shift(&a, &b, tol);
        // A tie with no shift keeps no shift.
        let shift = if best.share_within > shares[1] { best.row_shift } else { 0 };
        lines.push(line(
            t!("diff-label-row-shift"),
            t!(
                "diff-row-shift",
                moved = moved(shift),
                tol = tol,
                minus = floor_share(shares[0]),
                zero = floor_share(shares[1]),
                plus = floor_share(shares[2])
            ),
        ));
        shift
    } else {
        0
    };
    let b = shift_rows(&b, row_shift);
    let s = diff_stats(&a, &b, tol);
    let psnr = if s.psnr.is_infinite() {
        t!("diff-psnr-identical")
    } else {
        t!("diff-psnr", db = format!("{:.2}", s.psnr))
    };
    lines.push(line("PSNR".into(), psnr));
    let outside = |share: f64, n: usize| n - (share * n as f64).round() as usize;
    lines.push(line(
        within(),
        t!(
            "diff-within-all",
            share = floor_share(s.share_within_all),
            pixels = s.pixels,
            outside = outside(s.share_within_all, s.pixels),
            tol = tol
        ),
    ));
    lines.push(line(
        within(),
        if s.covered > 0 {
            t!(
                "diff-within-covered",
                share = floor_share(s.share_within_covered),
                pixels = s.covered,
                outside = outside(s.share_within_covered, s.covered)
            )
        } else {
            t!("diff-within-none")
        },
    ));
    lines.push(line(
        t!("diff-label-max"),
        if s.max_diff == 0 {
            "0".to_string()
        } else {
            t!("diff-max", diff = s.max_diff, x = s.max_at.0, y = s.max_at.1)
        },
    ));
    lines.push(line(t!("diff-label-mean"), t!("diff-mean", mean = format!("{:.3}", s.mean_abs))));

    let shifted = match row_shift {
        0 => String::new(),
        s if s > 0 => format!(" {}", t!("diff-caption-moved-down", rows = s.abs())),
        s => format!(" {}", t!("diff-caption-moved-up", rows = s.abs())),
    };
    let psnr_short = if s.psnr.is_infinite() { "∞".to_string() } else { format!("{:.1} dB", s.psnr) };
    let scale = enlargement(a.width(), a.height());
    let shown =
        if scale > 1 { format!(" {}", t!("diff-caption-shown", scale = scale)) } else { String::new() };
    let mut caption = t!(
        "diff-caption",
        a = file_name(&args.a),
        b = file_name(&args.b),
        shifted = shifted,
        shown = shown,
        psnr = psnr_short,
        tol = tol,
        all = floor_percent(s.share_within_all)
    );
    if s.covered > 0 {
        caption += &t!("diff-caption-covered", covered = floor_percent(s.share_within_covered));
    }
    let figure = heat_map_figure(&a, &b, scale, &caption);
    write_atomic(&out, &png_bytes(&figure))?;
    lines.push(line(t!("diff-label-wrote"), t!("diff-wrote", path = out.display(), max = HEAT_MAX)));
    Ok(DiffReport { stats: s, row_shift, out, lines })
}

/// A row shift in words: +1 is B moved one row down (B's row r − 1 against A's row r).
fn moved(shift: i32) -> String {
    match shift {
        0 => t!("diff-moved-none"),
        1 => t!("diff-moved-down-one"),
        -1 => t!("diff-moved-up-one"),
        s if s > 0 => t!("diff-moved-down", rows = s),
        s => t!("diff-moved-up", rows = -s),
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
    let bar = with_colorbar(&heat, (0.0, HEAT_MAX), &t!("diff-colorbar"));
    panels(&[Panel::new(bar, caption)], 1)
}
