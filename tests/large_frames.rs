//! Large frames (issue 11): `tutor render` draws straight into the 8-bit image, 11 bytes a
//! pixel instead of 20 (the float colour buffer and the per-pixel winners are gone), and its
//! image is the float frame's to the bit — at every size, both interpolations, every shader,
//! 1, 2 and 3 threads.

mod common;

use std::path::{Path, PathBuf};

use tutor::games101::{render, render_image_threads, Frame, Inputs, Shader};
use tutor::{Interpolation, Mesh, Texture};

fn asset(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("assets").join(name)
}

/// Fails unless `actual` is `expected` to the bit; on failure writes both images to the test
/// output folder and names the number of differing pixels and the first.
fn assert_same_image(what: &str, expected: &image::RgbImage, actual: &image::RgbImage) {
    assert_eq!(expected.dimensions(), actual.dimensions(), "{what}: size");
    let bad: Vec<(u32, u32, [u8; 3], [u8; 3])> = expected
        .enumerate_pixels()
        .zip(actual.pixels())
        .filter(|((_, _, e), a)| e != a)
        .map(|((x, y, e), a)| (x, y, e.0, a.0))
        .collect();
    if let Some(&(x, y, e, a)) = bad.first() {
        let stem = what.replace([' ', '/'], "_");
        let dir = common::output_dir();
        expected.save(dir.join(format!("{stem}.float.png"))).unwrap();
        actual.save(dir.join(format!("{stem}.rgb8.png"))).unwrap();
        panic!(
            "{what}: {} pixels differ, the first at column {x}, row {y}: {e:?} from the float frame, {a:?} \
             from the 8-bit one (both images in {})",
            bad.len(),
            dir.display()
        );
    }
}

/// Every shader in both interpolations at each size: the 8-bit frame on 1, 2 and 3 threads
/// against `render`'s float frame converted to an image. The number of pixels compared.
fn the_8_bit_frame_is_the_float_frames_image(what: &str, inputs: Inputs, sizes: &[(u32, u32)]) -> usize {
    let mut compared = 0;
    for &(width, height) in sizes {
        for interpolation in [Interpolation::Naive, Interpolation::PerspectiveCorrect] {
            let frame = Frame { width, height, interpolation, angle: 37.0, ..Frame::default() };
            for shader in Shader::ALL {
                let today = render(shader, inputs, &frame).unwrap();
                let expected = today.framebuffer.to_image();
                for threads in [1, 2, 3] {
                    let name =
                        format!("{what} {} {width}x{height} {interpolation:?} {threads}", shader.name());
                    let rgb8 = render_image_threads(shader, inputs, &frame, threads).unwrap();
                    assert_eq!(rgb8.stats, today.stats, "{name}: stats");
                    assert_eq!(rgb8.framebuffer.id, today.framebuffer.id, "{name}: ids");
                    assert_same_image(&name, &expected, &rgb8.framebuffer.into_image());
                }
                compared += today.framebuffer.covered_count();
            }
        }
    }
    compared
}

#[test]
fn the_8_bit_frame_of_a_generated_mesh_is_the_float_frames_image_bit_for_bit() {
    // 20 000 triangles, with uvs, and the tutor's own textures for the shaders that read them.
    let mesh = tutor::dense::bumpy_sphere(20_000);
    let texture = Texture::load(&asset("bricks.png")).unwrap();
    let height_map = Texture::load(&asset("bricks_height.png")).unwrap();
    let inputs = Inputs { mesh: &mesh, texture: Some(&texture), height_map: Some(&height_map) };
    // One pixel; a frame of one partial tile; odd sides with a partial last tile of 10 rows; a
    // wide strip; and a tall one whose tiles are a pixel wide.
    let sizes = [(1, 1), (97, 13), (333, 250), (640, 37), (3, 300)];
    let compared = the_8_bit_frame_is_the_float_frames_image("bumpy sphere", inputs, &sizes);
    assert!(compared > 100_000, "only {compared} covered pixels compared");
}

#[test]
#[ignore = "needs TUTOR_GAMES101_DIR"]
fn the_8_bit_frame_of_spot_is_the_float_frames_image_bit_for_bit() {
    let dir = PathBuf::from(std::env::var_os("TUTOR_GAMES101_DIR").expect("set TUTOR_GAMES101_DIR"));
    let mesh = Mesh::load(&dir.join("spot_triangulated_good.obj")).unwrap();
    let texture = Texture::load(&dir.join("spot_texture.png")).unwrap();
    let height_map = Texture::load(&dir.join("hmap.jpg")).unwrap();
    let inputs = Inputs { mesh: &mesh, texture: Some(&texture), height_map: Some(&height_map) };
    let sizes = [(700, 700), (333, 250), (1920, 1080), (97, 61)];
    let compared = the_8_bit_frame_is_the_float_frames_image("spot", inputs, &sizes);
    assert!(compared > 1_000_000, "only {compared} covered pixels compared");
}

#[test]
fn the_8_bit_frame_holds_11_bytes_a_pixel_and_the_draw_none_of_its_own() {
    let mesh = tutor::dense::bumpy_sphere(2_000);
    let triangles = mesh.triangles.len();
    let inputs = Inputs { mesh: &mesh, texture: None, height_map: None };
    let (width, height) = (1920, 1080);
    let pixels = (width * height) as usize;
    let frame = Frame { width, height, ..Frame::default() };
    for threads in [1, 2] {
        let rendered = render_image_threads(Shader::Phong, inputs, &frame, threads).unwrap();
        assert!(rendered.framebuffer.covered_count() > 200_000, "the sphere should be in view");
        // Colour 3 bytes (8-bit RGB), depth 4 (f32), id 4 (i32): the winners live in the ids.
        assert_eq!(rendered.framebuffer.heap_bytes(), 11 * pixels, "{threads} threads");
        // The draw's own memory grows with the triangles, not the pixels: some 320 bytes a
        // piece, at most twice that as its lists grow.
        let scratch = rendered.heap_bytes() - rendered.framebuffer.heap_bytes();
        assert!(scratch <= 1024 * triangles, "{threads} threads: the draw keeps {scratch} bytes");
        let per_pixel = rendered.heap_bytes() as f64 / pixels as f64;
        assert!(per_pixel <= 12.0, "{threads} threads: {per_pixel:.2} bytes a pixel");
        // The image is the colour buffer itself, turned top-down in place: no new bytes.
        let image = rendered.framebuffer.into_image();
        assert_eq!(image.into_raw().capacity(), 3 * pixels, "{threads} threads");
    }
    // The float frame, for comparison: colour 12, depth 4, id 4.
    let today = render(Shader::Phong, inputs, &frame).unwrap();
    assert_eq!(today.framebuffer.heap_bytes(), 20 * pixels);
}

#[test]
fn a_render_size_over_the_frame_budget_is_refused_in_one_line_and_writes_nothing() {
    let dir = common::scratch("large_frames", "budget");
    let out = dir.join("x.png");
    let o =
        common::tutor(&["render", "--shader", "phong", "--size", "8192x4321", "-o", out.to_str().unwrap()]);
    common::assert_fails_in_one_line(
        &o,
        "8192x4321 = 35 397 632 pixels is over the memory budget of 33 177 600 pixels (7680x4320) per frame of tutor render",
    );
    assert!(!out.exists());
    // A lesson keeps its own budget: 7680×4320 is too many pixels for `tutor run`.
    let lesson_out = dir.join("lesson");
    let o = common::tutor(&["run", "lesson4", "--size", "7680x4320", "--out", lesson_out.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && !err.contains("panicked"), "{err}");
    let first = err.lines().next().unwrap_or("");
    assert!(first.starts_with("error: "), "{err}");
    assert!(first.contains("over the memory budget of 16 777 216 pixels (4096x4096) per image"), "{err}");
    assert!(!lesson_out.exists());
}
