//! `tutor diff A.png B.png`: the numbers on images whose differences are known exactly, the
//! row shift of the GAMES101 framework, the heat map, and bad input answered with one line.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use image::{Rgb, RgbImage};
use tutor::compare::{compare_shifted, diff_image, diff_stats, shift_rows};
use tutor::diff_cmd::heat_map_figure;

/// Runs `tutor` in `dir`, so the default heat map lands there.
fn tutor_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tutor")).args(args).current_dir(dir).output().expect("tutor runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("diff").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Non-zero exit, one `error:` line naming every needle, no panic, no stdout.
fn assert_fails_naming(o: &Output, needles: &[&str]) {
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "expected failure; stdout: {}", stdout(o));
    assert!(!err.contains("panicked"), "{err}");
    assert!(err.starts_with("error: "), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "one line: {err}");
    for n in needles {
        assert!(err.contains(n), "stderr does not mention {n:?}: {err}");
    }
    assert!(o.stdout.is_empty(), "nothing printed before the error: {}", stdout(o));
}

/// The files in `dir` other than the inputs: none may be left by a failed diff.
fn written(dir: &Path, inputs: &[&str]) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| !inputs.contains(&n.as_str()))
        .collect()
}

/// 64×64: black on the left half (x < 32), grey 100 on the right half.
fn half_grey() -> RgbImage {
    RgbImage::from_fn(64, 64, |x, _| if x < 32 { Rgb([0, 0, 0]) } else { Rgb([100, 100, 100]) })
}

/// `half_grey` with red + 10 on the top-right quarter (y < 32, x ≥ 32): 1024 of the 4096
/// pixels, all of them among the 2048 non-black ones.
fn red_plus_10_on_a_quarter() -> RgbImage {
    let mut b = half_grey();
    for (x, y, p) in b.enumerate_pixels_mut() {
        if y < 32 && x >= 32 {
            p.0[0] += 10;
        }
    }
    b
}

/// The PSNR of 1024 pixels off by 10 on one channel of 4096 × 3 samples:
/// MSE = 1024 · 10² / 12288 = 25/3, PSNR = 10 · log10(255² / MSE) = 10 · log10(7803) ≈ 38.92 dB.
fn psnr_of_the_quarter() -> f64 {
    10.0 * (255.0f64.powi(2) / (1024.0 * 100.0 / 12288.0)).log10()
}

#[test]
fn identical_images_have_infinite_psnr_and_every_pixel_within() {
    let a = half_grey();
    let s = diff_stats(&a, &a.clone(), 0);
    assert!(s.psnr.is_infinite() && s.psnr > 0.0, "PSNR {}", s.psnr);
    assert_eq!((s.share_within_all, s.share_within_covered), (1.0, 1.0));
    assert_eq!((s.pixels, s.covered, s.max_diff, s.mean_abs), (4096, 2048, 0, 0.0));

    let dir = scratch("identical");
    a.save(dir.join("a.png")).unwrap();
    a.save(dir.join("same.png")).unwrap();
    let o = tutor_in(&dir, &["diff", "a.png", "same.png"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = stdout(&o);
    assert!(out.contains("PSNR          ∞ dB: the images are identical"), "{out}");
    assert!(out.contains("within 8      1.0000 of all 4096 pixels (0 differ"), "{out}");
    assert!(out.contains("within 8      1.0000 of the 2048 pixels non-black in A (0 do not)"), "{out}");
    assert!(out.contains("max diff      0\n"), "{out}");
}

#[test]
fn red_plus_10_on_a_quarter_of_the_pixels_gives_the_exact_shares_and_psnr() {
    let (a, b) = (half_grey(), red_plus_10_on_a_quarter());
    let s = diff_stats(&a, &b, 8);
    assert_eq!(s.share_within_all, 0.75, "3072 of 4096 pixels");
    assert_eq!(s.share_within_covered, 0.5, "1024 of the 2048 non-black pixels");
    assert_eq!((s.max_diff, s.max_at), (10, (32, 0)), "first reached at the quarter's top-left");
    assert!((s.mean_abs - 10240.0 / 12288.0).abs() < 1e-12, "mean {}", s.mean_abs);
    assert!((s.psnr - psnr_of_the_quarter()).abs() < 1e-9, "PSNR {}", s.psnr);
    assert!((s.psnr - 38.9226).abs() < 1e-3, "PSNR {}", s.psnr);
    // A tolerance of 10 takes the whole quarter in; 9 leaves it out.
    assert_eq!(diff_stats(&a, &b, 10).share_within_all, 1.0);
    assert_eq!(diff_stats(&a, &b, 9).share_within_all, 0.75);

    let dir = scratch("quarter");
    a.save(dir.join("a.png")).unwrap();
    b.save(dir.join("b.png")).unwrap();
    let o = tutor_in(&dir, &["diff", "a.png", "b.png"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = stdout(&o);
    for line in [
        "A             a.png  64x64",
        "PSNR          38.92 dB",
        "within 8      0.7500 of all 4096 pixels (1024 differ by more than 8 on some channel)",
        "within 8      0.5000 of the 2048 pixels non-black in A (1024 do not)",
        "max diff      10 at (x, y) = (32, 0), row 0 at the top",
        "mean |A − B|  0.833 per channel",
        "wrote         a_vs_b_diff.png",
    ] {
        assert!(out.contains(line), "missing {line:?} in\n{out}");
    }
    let o = tutor_in(&dir, &["diff", "a.png", "b.png", "--tolerance", "10", "-o", "t10.png"]);
    assert!(stdout(&o).contains("within 10     1.0000 of all 4096 pixels"), "{}", stdout(&o));
}

#[test]
fn the_heat_map_of_a_small_image_is_written_enlarged_with_its_colour_bar_beside_it() {
    let (a, b) = (half_grey(), red_plus_10_on_a_quarter());
    // The heat map itself: the quarter at 10/32 of the colour scale, the rest at 0.
    let heat = diff_image(&a, &b);
    let hot = tutor::framebuffer::to_rgb8(tutor::figure::colormap(10.0 / 32.0));
    let cold = tutor::framebuffer::to_rgb8(tutor::figure::colormap(0.0));
    assert_eq!(heat.get_pixel(40, 10).0, hot);
    assert_eq!(heat.get_pixel(40, 40).0, cold);
    assert_eq!(heat.get_pixel(10, 10).0, cold);

    let dir = scratch("heat_map");
    a.save(dir.join("a.png")).unwrap();
    b.save(dir.join("b.png")).unwrap();
    let o = tutor_in(&dir, &["diff", "a.png", "b.png"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let fig =
        image::open(dir.join("a_vs_b_diff.png")).expect("the default heat map A_vs_B_diff.png").to_rgb8();
    // 64 px is enlarged ×8 to 512; the colour bar and its labels add width on the right, the
    // caption height above.
    assert_eq!(tutor::diff_cmd::enlargement(64, 64), 8);
    let (w, h) = fig.dimensions();
    assert!((512 + 100..512 + 300).contains(&w) && (512 + 20..512 + 80).contains(&h), "{w}x{h}");
    // The quarter is 256×256 figure pixels of the 10/32 colour (plus at most a few rows of the
    // colour bar that round to the same colour).
    let n_hot = fig.pixels().filter(|p| p.0 == hot).count();
    assert!((256 * 256..256 * 256 + 18 * 4).contains(&n_hot), "{n_hot} pixels of the 10/32 colour");
    assert_eq!(heat_map_figure(&a, &b, 8, "x").dimensions(), (w, h), "the caption takes one line");
    assert_eq!(written(&dir, &["a.png", "b.png"]), ["a_vs_b_diff.png"], "no temporary file left");
}

#[test]
fn shift_rows_finds_an_image_one_row_lower_and_matches_compare_shifted() {
    // A grey square on black, and the same square one row lower (as the course's images are).
    let a = RgbImage::from_fn(40, 40, |x, y| {
        if (10..30).contains(&x) && (8..24).contains(&y) {
            Rgb([200, 120, 40])
        } else {
            Rgb([0, 0, 0])
        }
    });
    let lower =
        RgbImage::from_fn(40, 40, |x, y| if y == 0 { Rgb([0, 0, 0]) } else { *a.get_pixel(x, y - 1) });
    // B's row r − s against A's row r: the lower square needs s = −1.
    for s in [-1, 0, 1] {
        let c = compare_shifted(&a, &lower, 8, s);
        let d = diff_stats(&a, &shift_rows(&lower, s), 8);
        assert_eq!(c.share_within, d.share_within_covered, "shift {s}");
        assert!(c.psnr == d.psnr || (c.psnr - d.psnr).abs() < 1e-9, "shift {s}");
    }
    assert!(diff_stats(&a, &shift_rows(&lower, -1), 0).psnr.is_infinite());

    let dir = scratch("shift");
    a.save(dir.join("a.png")).unwrap();
    lower.save(dir.join("lower.png")).unwrap();
    let plain = stdout(&tutor_in(&dir, &["diff", "a.png", "lower.png"]));
    // Unshifted, the square's top row is black in B: 20 of A's 320 non-black pixels differ.
    assert!(plain.contains("within 8      0.9375 of the 320 pixels non-black in A (20 do not)"), "{plain}");
    let o = tutor_in(&dir, &["diff", "a.png", "lower.png", "--shift-rows"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = stdout(&o);
    assert!(out.contains("row shift     -1: B moved 1 row up"), "{out}");
    assert!(out.contains("0.9375 at 0"), "{out}");
    assert!(out.contains("∞ dB: the images are identical"), "{out}");
    // Identical images keep shift 0 even where another shift ties.
    let o = tutor_in(&dir, &["diff", "a.png", "a.png", "--shift-rows", "-o", "same.png"]);
    assert!(stdout(&o).contains("row shift     0: B as it is"), "{}", stdout(&o));
}

#[test]
fn a_jpeg_is_read_like_a_png() {
    let dir = scratch("jpeg");
    let a = RgbImage::from_pixel(32, 32, Rgb([90, 140, 200]));
    a.save(dir.join("a.png")).unwrap();
    a.save(dir.join("a.jpg")).unwrap();
    let o = tutor_in(&dir, &["diff", "a.png", "a.jpg"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = stdout(&o);
    // A flat colour survives JPEG within a few levels.
    assert!(out.contains("within 8      1.0000 of all 1024 pixels"), "{out}");
    assert!(out.contains("B             a.jpg  32x32"), "{out}");
}

#[test]
fn images_of_different_sizes_are_refused_naming_both_sizes() {
    let dir = scratch("sizes");
    half_grey().save(dir.join("a.png")).unwrap();
    RgbImage::new(32, 16).save(dir.join("small.png")).unwrap();
    let o = tutor_in(&dir, &["diff", "a.png", "small.png", "-o", "d.png"]);
    assert_fails_naming(&o, &["a.png is 64x64", "small.png is 32x16", "same size"]);
    assert!(written(&dir, &["a.png", "small.png"]).is_empty(), "nothing written");
}

#[test]
fn a_missing_file_or_a_file_that_is_no_image_is_named_with_what_to_do() {
    let dir = scratch("bad_input");
    half_grey().save(dir.join("a.png")).unwrap();
    std::fs::write(dir.join("notes.png"), "not an image").unwrap();
    let o = tutor_in(&dir, &["diff", "a.png", "missing.png"]);
    assert_fails_naming(&o, &["cannot read missing.png", "check the path"]);
    let o = tutor_in(&dir, &["diff", "missing.png", "a.png"]);
    assert_fails_naming(&o, &["cannot read missing.png"]);
    let o = tutor_in(&dir, &["diff", "notes.png", "a.png"]);
    assert_fails_naming(&o, &["notes.png is not a readable image", "PNG and JPEG"]);
    assert!(written(&dir, &["a.png", "notes.png"]).is_empty(), "nothing written");
}

#[test]
fn an_unwritable_output_or_an_input_as_output_is_refused_and_leaves_no_file() {
    let dir = scratch("bad_output");
    half_grey().save(dir.join("a.png")).unwrap();
    red_plus_10_on_a_quarter().save(dir.join("b.png")).unwrap();
    let o = tutor_in(&dir, &["diff", "a.png", "b.png", "-o", "no/such/folder/d.png"]);
    assert_fails_naming(&o, &["cannot write no/such/folder/d.png", "folder exists"]);
    let o = tutor_in(&dir, &["diff", "a.png", "b.png", "-o", "b.png"]);
    assert_fails_naming(&o, &["-o b.png is one of the inputs"]);
    let o = tutor_in(&dir, &["diff", "a.png", "b.png", "-o", "d.jpg"]);
    assert_fails_naming(&o, &["PNG", "d.png"]);
    // A folder in the way of the heat map.
    std::fs::create_dir(dir.join("taken.png")).unwrap();
    let o = tutor_in(&dir, &["diff", "a.png", "b.png", "-o", "taken.png"]);
    assert_fails_naming(&o, &["cannot write taken.png"]);
    assert_eq!(written(&dir, &["a.png", "b.png"]), ["taken.png"], "no partial or temporary file");
    let o = tutor_in(&dir, &["diff", "a.png", "b.png", "--tolerance", "256"]);
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("0..=255"));
}
