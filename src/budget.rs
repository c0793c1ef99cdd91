//! The memory budget: what the tutor refuses up front, with a one-line error that names the
//! budget, instead of running out of memory part way. Every limit keeps one command's memory
//! under about 2 GiB (the machine this runs on has more; a learner's laptop may not).
//!
//! | input | budget | why |
//! | --- | --- | --- |
//! | an image to draw (`--size`, a scene's width × height) | [`MAX_PIXELS`] | `tutor raster` keeps some 120 bytes a pixel |
//! | a frame of `tutor render` (and `tutor trace`) | [`MAX_FRAME_PIXELS`] | drawn straight into the 8-bit image: 11 bytes a pixel |
//! | an image to read (texture, height map, `tutor diff`) | [`MAX_TEXELS`] | 16 bytes a texel as floats, and the decoder's own copy |
//! | a model (OBJ) | [`MAX_MODEL_BYTES`], [`MAX_TRIANGLES`] | some 700 bytes a triangle through the vertex stage and the draw |
//! | a scene file (JSON) | [`MAX_SCENE_BYTES`], [`MAX_TRIANGLES`] | parsed JSON takes about 10 times its text |

use std::path::Path;

use crate::error::{Result, TutorError};

/// Pixels of an image the tutor draws: 16 777 216, e.g. 4096×4096 or 8192×2048.
pub const MAX_PIXELS: u64 = 1 << 24;

/// Pixels of a frame `tutor render` draws: 33 177 600, 7680×4320 (8K). It draws into the 8-bit
/// image with depth and ids, 11 bytes a pixel (365 MB at 7680×4320); `tutor trace` draws the same
/// frame with float colours, 20 bytes a pixel (664 MB).
pub const MAX_FRAME_PIXELS: u64 = 7680 * 4320;

/// Texels of an image the tutor reads: 16 777 216, e.g. 4096×4096.
pub const MAX_TEXELS: u64 = 1 << 24;

/// Triangles of a model or a scene: 1 048 576 (Spot has 5 856).
pub const MAX_TRIANGLES: u64 = 1 << 20;

/// Bytes of an OBJ file: 256 MiB.
pub const MAX_MODEL_BYTES: u64 = 256 << 20;

/// Bytes of a scene file: 64 MiB.
pub const MAX_SCENE_BYTES: u64 = 64 << 20;

/// A size in words: "16 777 216".
fn grouped(n: u64) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i) % 3 == 0 {
            out.push(' ');
        }
        out.push(c);
    }
    out
}

fn over(what: String, budget: String, advice: &str) -> TutorError {
    TutorError::Budget { what, budget, advice: advice.to_string() }
}

/// Refuses a `width`×`height` image to draw beyond [`MAX_PIXELS`].
pub fn check_pixels(width: u32, height: u32, advice: &str) -> Result<()> {
    pixels_within(width, height, (MAX_PIXELS, "4096x4096", &crate::t!("budget-per-image")), advice)
}

/// Refuses a `width`×`height` frame of `tutor render` beyond [`MAX_FRAME_PIXELS`].
pub fn check_frame_pixels(width: u32, height: u32, advice: &str) -> Result<()> {
    pixels_within(width, height, (MAX_FRAME_PIXELS, "7680x4320", &crate::t!("budget-per-frame")), advice)
}

/// Refuses a `width`×`height` image beyond `limit` pixels, the budget written as `size` and `per`.
fn pixels_within(width: u32, height: u32, (limit, size, per): (u64, &str, &str), advice: &str) -> Result<()> {
    let n = width as u64 * height as u64;
    if n > limit {
        return Err(over(
            crate::t!("budget-pixels", w = width, h = height, n = grouped(n)),
            crate::t!("budget-pixels-limit", limit = grouped(limit), size = size, per = per),
            advice,
        ));
    }
    Ok(())
}

/// Refuses an image to read, `width`×`height` texels, from `path` beyond [`MAX_TEXELS`].
pub fn check_texels(path: &Path, width: u32, height: u32) -> Result<()> {
    let n = width as u64 * height as u64;
    if n > MAX_TEXELS {
        return Err(over(
            crate::t!("budget-texels", path = path.display(), w = width, h = height, n = grouped(n)),
            crate::t!("budget-texels-limit", limit = grouped(MAX_TEXELS)),
            &crate::t!("budget-scale-down"),
        ));
    }
    Ok(())
}

/// Refuses `count` triangles of `path` beyond [`MAX_TRIANGLES`].
pub fn check_triangles(path: &Path, count: u64) -> Result<()> {
    if count > MAX_TRIANGLES {
        return Err(over(
            crate::t!("budget-triangles", path = path.display(), n = grouped(count)),
            crate::t!("budget-triangles-limit", limit = grouped(MAX_TRIANGLES)),
            &crate::t!("budget-decimate"),
        ));
    }
    Ok(())
}

/// Refuses a file of `len` bytes beyond `budget` (a model's or a scene's).
pub fn check_file_size(path: &Path, len: u64, budget: u64, kind: &str) -> Result<()> {
    if len > budget {
        return Err(over(
            crate::t!("budget-bytes", path = path.display(), n = grouped(len)),
            crate::t!("budget-bytes-limit", mib = budget >> 20, kind = crate::t!(kind)),
            &crate::t!("budget-smaller-file"),
        ));
    }
    Ok(())
}

/// Reads a file after checking its size against `budget`.
#[cfg(feature = "native")]
pub fn read_within(path: &Path, budget: u64, kind: &str) -> Result<Vec<u8>> {
    let read_err = |cause| TutorError::Read { path: path.to_path_buf(), cause };
    let len = std::fs::metadata(path).map_err(read_err)?.len();
    check_file_size(path, len, budget, kind)?;
    std::fs::read(path).map_err(read_err)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_are_written_in_groups_of_three_digits() {
        assert_eq!(grouped(16_777_216), "16 777 216");
        assert_eq!(grouped(999), "999");
        assert_eq!(grouped(1000), "1 000");
    }

    #[test]
    fn an_image_over_the_budget_is_refused_with_a_message_naming_it() {
        assert!(check_pixels(4096, 4096, "").is_ok());
        let e = check_pixels(8192, 8192, "use a smaller --size").unwrap_err().to_string();
        assert_eq!(
            e,
            "8192x8192 = 67 108 864 pixels is over the memory budget of 16 777 216 pixels (4096x4096) per image; use a smaller --size"
        );
    }

    #[test]
    fn a_frame_of_render_may_be_7680x4320_and_no_more() {
        assert!(check_frame_pixels(7680, 4320, "").is_ok());
        assert!(check_pixels(7680, 4320, "").is_err(), "the lessons keep their budget");
        let e = check_frame_pixels(8192, 4321, "use a smaller --size").unwrap_err().to_string();
        assert_eq!(
            e,
            "8192x4321 = 35 397 632 pixels is over the memory budget of 33 177 600 pixels (7680x4320) per frame of tutor render; use a smaller --size"
        );
    }
}
