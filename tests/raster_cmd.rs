//! `tutor raster`: small scenes in tests/scenes/ with hand-computed values, read back from the
//! `.npy` files the command writes; and bad inputs, each with an error naming the problem and
//! no files written.

use std::path::{Path, PathBuf};

use tutor::raster_cmd;
use tutor::scene_file::SceneFile;

fn scene(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/scenes").join(name)
}

/// A fresh, not yet existing output folder for one test.
fn out_dir(test: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("raster_cmd").join(test);
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// Runs the command on a scene from tests/scenes into a fresh folder.
fn raster(name: &str, test: &str) -> PathBuf {
    let out = out_dir(test);
    raster_cmd::run(&scene(name), &out).unwrap_or_else(|e| panic!("{name}: {e:#}"));
    out
}

/// An `.npy` file read back: its shape, dtype string and values.
struct Npy<T> {
    shape: Vec<u64>,
    dtype: String,
    data: Vec<T>,
}

impl<T: Copy> Npy<T> {
    /// The value at `[row, col]` (H×W) or `[row, col, channel]` (H×W×C).
    fn at(&self, row: usize, col: usize, channel: usize) -> T {
        let w = self.shape[1] as usize;
        let c = self.shape.get(2).copied().unwrap_or(1) as usize;
        self.data[(row * w + col) * c + channel]
    }
}

fn read<T: npyz::Deserialize>(dir: &Path, file: &str) -> Npy<T> {
    let bytes = std::fs::read(dir.join(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
    let npy = npyz::NpyFile::new(&bytes[..]).unwrap();
    let (shape, dtype) = (npy.shape().to_vec(), npy.dtype().descr().trim_matches('\'').to_string());
    Npy { shape, dtype, data: npy.into_vec::<T>().unwrap() }
}

fn assert_close(actual: f32, expected: f32, tol: f32, what: &str) {
    assert!((actual - expected).abs() <= tol, "{what}: expected {expected} ± {tol}, got {actual}");
}

/// The error of running a bad scene; it must leave the output folder absent.
fn error_of(name: &str, test: &str) -> String {
    let out = out_dir(test);
    let err = raster_cmd::run(&scene(name), &out).expect_err("a bad scene must give an error");
    assert!(!out.exists(), "{name}: nothing may be written on error, but {} exists", out.display());
    format!("{err:#}")
}

#[test]
fn buffers_have_the_documented_shapes_and_little_endian_dtypes() {
    let out = raster("textured.json", "shapes");
    for (file, shape, dtype) in [
        ("count.npy", vec![16, 16], "<i4"),
        ("id.npy", vec![16, 16], "<i4"),
        ("depth.npy", vec![16, 16], "<f4"),
        ("attr_persp.npy", vec![16, 16, 4], "<f4"),
        ("attr_noperspective.npy", vec![16, 16, 4], "<f4"),
        ("tex_nearest.npy", vec![16, 16, 4], "<f4"),
        ("tex_linear.npy", vec![16, 16, 4], "<f4"),
    ] {
        let bytes = std::fs::read(out.join(file)).unwrap();
        let npy = npyz::NpyFile::new(&bytes[..]).unwrap();
        assert_eq!(npy.shape(), &shape[..], "{file} shape");
        assert_eq!(npy.dtype().descr(), format!("'{dtype}'"), "{file} dtype");
    }
    for png in
        ["coverage.png", "debug_triangles.png", "debug_depth.png", "debug_attr.png", "debug_texture.png"]
    {
        assert!(image::open(out.join(png)).is_ok(), "{png} is a readable image");
    }
}

#[test]
fn one_triangle_covers_the_centres_below_its_hypotenuse_and_not_those_on_it() {
    // Screen (0,0), (8,0), (0,8): centre (x + 0.5, y + 0.5) is inside when x + y < 7; on the
    // hypotenuse (x + y = 7, a right edge) it is not covered by the top-left rule.
    let out = raster("one_triangle.json", "one_triangle_coverage");
    let (count, id) = (read::<i32>(&out, "count.npy"), read::<i32>(&out, "id.npy"));
    let coverage = image::open(out.join("coverage.png")).unwrap().to_luma8();
    for row in 0..8u32 {
        for col in 0..8u32 {
            let y = 7 - row;
            let inside = col + y <= 6;
            let (r, c) = (row as usize, col as usize);
            assert_eq!(count.at(r, c, 0), inside as i32, "count at row {row}, col {col}");
            assert_eq!(id.at(r, c, 0), if inside { 0 } else { -1 }, "id at row {row}, col {col}");
            assert_eq!(
                coverage.get_pixel(col, row).0[0],
                if inside { 255 } else { 0 },
                "coverage.png at {col}, {row}"
            );
        }
    }
    assert_eq!(count.data.iter().sum::<i32>(), 28);
}

#[test]
fn row_zero_of_every_buffer_is_the_top_of_the_image() {
    let out = raster("one_triangle.json", "row_zero_is_top");
    let id = read::<i32>(&out, "id.npy");
    // Screen pixel (0, 0), the triangle's right-angle corner, is the last row.
    assert_eq!(id.at(7, 0, 0), 0, "bottom-left pixel is covered");
    // Screen pixel (0, 7) has its centre on the hypotenuse: not covered.
    assert_eq!(id.at(0, 0, 0), -1, "top-left pixel is not covered");
    assert_eq!(id.at(1, 0, 0), 0, "screen pixel (0, 6) is covered");
}

#[test]
fn depth_is_window_depth_of_the_winner_and_one_where_nothing_was_drawn() {
    let out = raster("one_triangle.json", "depth_window");
    let (depth, id) = (read::<f32>(&out, "depth.npy"), read::<i32>(&out, "id.npy"));
    for (d, id) in depth.data.iter().zip(&id.data) {
        // NDC z 0.5 → (0.5 + 1)/2 = 0.75.
        assert_close(*d, if *id >= 0 { 0.75 } else { 1.0 }, 1e-6, "depth");
    }
    // NDC z 0, 0.5, 0 at the vertices; screen pixel (7, 0) has β = 7.5/16 = 0.46875.
    let out = raster("perspective.json", "depth_affine");
    let depth = read::<f32>(&out, "depth.npy");
    assert_close(depth.at(15, 7, 0), (0.5 * 0.46875 + 1.0) / 2.0, 1e-6, "depth at screen (7, 0)");
}

#[test]
fn attr_next_to_a_vertex_is_close_to_that_vertex_and_missing_attr_is_zero() {
    // Screen pixel (0, 0): centre (0.5, 0.5), α = 1 − 1/16 − 1/16 = 0.875, β = γ = 0.0625.
    let out = raster("one_triangle.json", "attr_near_vertex");
    let attr = read::<f32>(&out, "attr_persp.npy");
    for (ch, expected) in [0.875, 0.0625, 0.0625, 0.0625].into_iter().enumerate() {
        // attr[3] is 1 only at vertex 2 (the others leave it out, so 0): γ = 0.0625.
        assert_close(attr.at(7, 0, ch), expected, 1e-6, &format!("attr[{ch}] at screen (0, 0)"));
    }
    for ch in 0..4 {
        assert_eq!(attr.at(0, 7, ch), 0.0, "uncovered pixels hold 0");
    }
}

#[test]
fn with_equal_w_both_interpolations_agree() {
    let out = raster("one_triangle.json", "equal_w");
    let (persp, naive) = (read::<f32>(&out, "attr_persp.npy"), read::<f32>(&out, "attr_noperspective.npy"));
    let worst = persp.data.iter().zip(&naive.data).map(|(a, b)| (a - b).abs()).fold(0.0, f32::max);
    assert!(worst < 1e-6, "with w = 1 everywhere the modes must agree; largest difference {worst}");
}

#[test]
fn perspective_correct_and_screen_space_attr_differ_when_w_differs() {
    // Screen pixel (7, 0): α = 0.5, β = 0.46875, γ = 0.03125; w = 1, 4, 1.
    // Screen-space: attr[0] = β, attr[1] = γ. Perspective-correct (3.2): divide by w first,
    // attr[0] = (β/4)/(α + β/4 + γ) = 0.1171875/0.6484375, attr[1] = γ/0.6484375.
    let out = raster("perspective.json", "persp_vs_naive");
    let (persp, naive) = (read::<f32>(&out, "attr_persp.npy"), read::<f32>(&out, "attr_noperspective.npy"));
    assert_close(naive.at(15, 7, 0), 0.46875, 1e-6, "screen-space attr[0]");
    assert_close(naive.at(15, 7, 1), 0.03125, 1e-6, "screen-space attr[1]");
    assert_close(persp.at(15, 7, 0), 0.1171875 / 0.6484375, 1e-5, "perspective-correct attr[0]");
    assert_close(persp.at(15, 7, 1), 0.03125 / 0.6484375, 1e-5, "perspective-correct attr[1]");
}

#[test]
fn count_has_every_fragment_and_id_the_nearest_earliest_triangle() {
    let out = raster("overlap.json", "overlap");
    let (count, id, depth) =
        (read::<i32>(&out, "count.npy"), read::<i32>(&out, "id.npy"), read::<f32>(&out, "depth.npy"));
    // The quad (0, 1) covers each of the 64 pixels once (its diagonal is not hit twice:
    // triangle 0 owns the 8 centres on it, so 28 + 8 = 36 pixels with x ≥ y), the small
    // triangle 6 pixels, the copy 3 of triangle 0 those 36 pixels again.
    assert_eq!(count.data.iter().sum::<i32>(), 64 + 6 + 36);
    for d in 0..8 {
        assert_eq!(
            count.at(7 - d, d, 0) - (2..=3).contains(&d) as i32,
            2,
            "diagonal pixel ({d}, {d}) is in 0 and 3 only"
        );
    }
    // Triangle 2 covers screen (x, y) with x, y ≥ 2 and x + y ≤ 6: nearer, it wins there.
    for (x, y) in [(2, 2), (2, 3), (2, 4), (3, 2), (3, 3), (4, 2)] {
        let row = 7 - y;
        assert_eq!(id.at(row, x, 0), 2, "id at screen ({x}, {y})");
        let expected = 2 + (x >= y) as i32;
        assert_eq!(
            count.at(row, x, 0),
            expected,
            "count at screen ({x}, {y}): quad, triangle 2, the copy 3 where x ≥ y"
        );
        assert_close(depth.at(row, x, 0), 0.25, 1e-6, "depth of triangle 2");
    }
    // Screen (7, 0) lies in triangle 0 and its copy 3, at equal depth: the earlier one stays.
    assert_eq!((id.at(7, 7, 0), count.at(7, 7, 0)), (0, 2), "tie at screen (7, 0)");
    assert!(id.data.iter().all(|&i| (0..=2).contains(&i)), "every pixel is won by 0, 1 or 2");

    let r = raster_cmd::rasterize(&SceneFile::load(&scene("overlap.json")).unwrap(), None);
    assert_eq!((r.stats.triangles, r.stats.degenerate, r.stats.behind_near), (6, 1, 1));
    assert_eq!(
        r.stats.fragments as i32,
        count.data.iter().sum::<i32>(),
        "count.npy sums to the draw's fragments"
    );
}

#[test]
fn a_triangle_behind_the_camera_is_clipped_at_the_near_plane_not_wrapped() {
    // Only screen rows 10 and 11 (image rows 5 and 4) lie in the clipped band; unclipped,
    // vertex 0 would land at the top of the image.
    let out = raster("near_clip.json", "near_clip");
    let count = read::<i32>(&out, "count.npy");
    for row in (0..16).filter(|r| *r != 4 && *r != 5) {
        assert!((0..16).all(|c| count.at(row, c, 0) == 0), "row {row} must be empty");
    }
    assert!((4..14).all(|c| count.at(4, c, 0) == 1) && (3..16).all(|c| count.at(5, c, 0) == 1));
    // The cut is at screen y 10.24 (w = 5/7, attr 3/7, z −1), the top edge at 12.4 (w = 2,
    // attr 0, z 0.5); at the centre of screen row 10, s = 0.26/2.16 of the way up. Screen-space
    // attributes at the cut follow OpenGL's noperspective rule: linear in screen space along
    // the cut edge, whose far end (w = −1) projects to NDC y = 1, so the cut holds
    // 0 + (0.28 − 0.55)/(1 − 0.55)·(1 − 0) = −0.6.
    let (persp, naive, depth) = (
        read::<f32>(&out, "attr_persp.npy"),
        read::<f32>(&out, "attr_noperspective.npy"),
        read::<f32>(&out, "depth.npy"),
    );
    assert_close(naive.at(5, 8, 0), -0.6 * 1.9 / 2.16, 1e-5, "screen-space attr[0], screen row 10");
    assert_close(persp.at(5, 8, 0), 0.408_602, 1e-5, "perspective-correct attr[0], screen row 10");
    assert_close(depth.at(5, 8, 0), 0.090_278, 1e-5, "window depth, screen row 10");
    assert_close(persp.at(4, 8, 0), 2.0 / 7.0, 1e-5, "perspective-correct attr[0], screen row 11");
    assert_close(depth.at(4, 8, 0), 7.0 / 16.0, 1e-5, "window depth, screen row 11");
    let r = raster_cmd::rasterize(&SceneFile::load(&scene("near_clip.json")).unwrap(), None);
    assert_eq!((r.stats.clipped, r.stats.skipped()), (1, 0));
}

#[test]
fn texture_samples_are_the_checker_texels_at_the_pixel_uv() {
    // uv = ((col + 0.5)/16, 1 − (row + 0.5)/16) on the 512×512 checker: the nearest texel is
    // (32·col + 16, 32·row + 16); bilinear sits halfway between texels 15 and 16 both ways.
    let out = raster("textured.json", "texture");
    let checker =
        image::open(Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/checker.png")).unwrap().to_rgba8();
    let texel = |i: u32, j: u32, ch: usize| checker.get_pixel(i, j).0[ch] as f32 / 255.0;
    let (nearest, linear) = (read::<f32>(&out, "tex_nearest.npy"), read::<f32>(&out, "tex_linear.npy"));
    for (row, col) in [(0, 0), (15, 0), (3, 7), (8, 8), (15, 15), (10, 1)] {
        let (i, j) = (32 * col as u32 + 16, 32 * row as u32 + 16);
        for ch in 0..4 {
            assert_close(
                nearest.at(row, col, ch),
                texel(i, j, ch),
                1e-6,
                &format!("nearest [{row}, {col}, {ch}]"),
            );
            let mean =
                (texel(i - 1, j - 1, ch) + texel(i, j - 1, ch) + texel(i - 1, j, ch) + texel(i, j, ch)) / 4.0;
            assert_close(linear.at(row, col, ch), mean, 1e-5, &format!("bilinear [{row}, {col}, {ch}]"));
        }
    }
    // uv (0, 0) is the blue square, at the bottom-left of the image.
    assert!(nearest.at(15, 0, 2) > 0.5 && nearest.at(15, 0, 0) < 0.5, "bottom-left is blue");
}

#[test]
fn texture_outputs_of_an_earlier_run_are_removed_when_the_scene_has_none() {
    let out = raster("textured.json", "stale_texture");
    assert!(out.join("tex_nearest.npy").exists());
    let written = raster_cmd::run(&scene("one_triangle.json"), &out).unwrap();
    for stale in ["tex_nearest.npy", "tex_linear.npy", "debug_texture.png"] {
        assert!(!out.join(stale).exists(), "{stale} of the textured scene must not remain");
    }
    let names: Vec<_> =
        written.iter().map(|p| p.file_name().unwrap().to_string_lossy().into_owned()).collect();
    assert_eq!(
        names,
        [
            "coverage.png",
            "count.npy",
            "id.npy",
            "depth.npy",
            "attr_persp.npy",
            "attr_noperspective.npy",
            "debug_triangles.png",
            "debug_depth.png",
            "debug_attr.png"
        ]
    );
}

#[test]
fn the_example_scene_renders_with_its_texture_and_counts_add_up() {
    let example = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/example.json");
    let out = out_dir("example");
    let written = raster_cmd::run(&example, &out).unwrap();
    assert_eq!(written.len(), 12, "6 buffers, 2 texture buffers, coverage and 4 debug images");
    let count = read::<i32>(&out, "count.npy");
    assert_eq!(count.shape, [240, 320]);
    let r = raster_cmd::rasterize(&SceneFile::load(&example).unwrap(), None);
    assert_eq!(count.data.iter().sum::<i32>() as usize, r.stats.fragments);
    assert_eq!((r.stats.triangles, r.stats.clipped, r.stats.behind_near), (5, 1, 1));
    let id = read::<i32>(&out, "id.npy");
    assert_eq!(id.dtype, "<i4");
    assert_eq!(id.data.iter().filter(|&&i| i >= 0).count(), r.covered());
}

#[test]
fn a_missing_scene_file_is_named_in_the_error() {
    let e = error_of("no_such_scene.json", "missing_scene");
    assert!(e.contains("no_such_scene.json") && e.contains("cannot read"), "{e}");
    assert_eq!(e.matches("No such file").count(), 1, "the cause once, not twice: {e}");
}

#[test]
fn malformed_json_is_reported_with_its_file_and_line() {
    let e = error_of("bad_malformed.json", "malformed");
    assert!(
        e.contains("bad_malformed.json") && e.contains("not valid scene JSON") && e.contains("line"),
        "{e}"
    );
}

#[test]
fn a_triangle_with_two_vertices_is_rejected_naming_the_triangle() {
    let e = error_of("bad_two_vertices.json", "two_vertices");
    assert!(e.contains("triangle 0 has 2 vertices") && e.contains("exactly 3"), "{e}");
}

#[test]
fn a_clip_position_with_three_numbers_is_rejected_naming_triangle_and_vertex() {
    let e = error_of("bad_clip_three.json", "clip_three");
    assert!(e.contains("triangle 1, vertex 1") && e.contains("4 numbers") && e.contains("found 3"), "{e}");
}

#[test]
fn a_vertex_without_clip_is_rejected_naming_the_triangle() {
    let e = error_of("bad_vertex_without_clip.json", "no_clip");
    assert!(e.contains("triangle 0") && e.contains("clip"), "{e}");
}

#[test]
fn width_zero_and_width_9000_are_rejected_with_the_allowed_range() {
    for (file, value) in [("bad_width_zero.json", "is 0"), ("bad_width_9000.json", "is 9000")] {
        let e = error_of(file, file);
        assert!(e.contains("\"width\"") && e.contains(value) && e.contains("1 to 8192"), "{e}");
    }
}

#[test]
fn a_number_beyond_f32_range_is_rejected_not_turned_into_infinity() {
    let e = error_of("bad_non_finite.json", "non_finite");
    assert!(e.contains("triangle 0, vertex 1") && e.contains("1e39") && e.contains("finite"), "{e}");
}

#[test]
fn a_missing_texture_is_named_in_the_error() {
    let e = error_of("bad_missing_texture.json", "missing_texture");
    assert!(
        e.contains("no_such_texture.png")
            && e.contains("texture")
            && e.contains("relative to the scene file"),
        "{e}"
    );
}

#[test]
fn an_unwritable_output_folder_gives_a_clear_error() {
    let dir = out_dir("unwritable");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("a_file");
    std::fs::write(&file, b"not a folder").unwrap();
    let out = file.join("out");
    let e = format!("{:#}", raster_cmd::run(&scene("one_triangle.json"), &out).unwrap_err());
    assert!(e.contains("cannot write") && e.contains("a_file") && e.contains("--out"), "{e}");
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1, "nothing but the file itself");
}
