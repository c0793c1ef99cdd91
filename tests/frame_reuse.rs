//! A frame drawn into the memory of the one before ([`render_into`]: the previous frame's
//! pixels cleared, its vertex buffer and pieces reused) is the frame a fresh [`render`] draws,
//! to the bit — whatever came before: another angle, another shader, a model moved aside or out
//! of view, another size; on one thread and on tiles.

use std::path::Path;

use glam::{Mat4, Vec3};
use tutor::games101::{render, render_into, render_into_threads, Frame, Inputs, Rendered, Shader};
use tutor::{Framebuffer, Mesh, Texture};

fn asset(name: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("assets").join(name)
}

/// Every number of a framebuffer as bits, so that −0, NaN and ∞ compare exactly.
fn bits(fb: &Framebuffer) -> (Vec<[u32; 3]>, Vec<u32>, Vec<i32>) {
    let color = fb.color.iter().map(|c| c.to_array().map(f32::to_bits)).collect();
    let depth = fb.depth.iter().map(|z| z.to_bits()).collect();
    (color, depth, fb.id.clone())
}

/// The frames in the order they are drawn into one target: they move the model about, away
/// (nothing drawn) and back, and change the size twice.
fn frames() -> Vec<(Shader, Frame)> {
    let moved = |x: f32| Some(Mat4::from_translation(Vec3::new(x, 0.0, 0.0)));
    let small = Frame { width: 160, height: 120, angle: 20.0, ..Frame::default() };
    vec![
        (Shader::Phong, small),
        (Shader::Normal, Frame { angle: 80.0, fit: moved(0.6), ..small }),
        (Shader::Texture, Frame { angle: 200.0, fit: moved(-0.7), ..small }),
        // The model far to the side: the frame draws nothing.
        (Shader::Phong, Frame { fit: moved(40.0), ..small }),
        (Shader::Bump, Frame { angle: 300.0, ..small }),
        (Shader::Displacement, Frame { width: 97, height: 61, angle: 10.0, ..Frame::default() }),
        (Shader::Phong, Frame { width: 97, height: 61, angle: 170.0, fit: moved(0.5), ..Frame::default() }),
        (Shader::Normal, small),
    ]
}

#[test]
fn a_frame_drawn_into_the_one_before_is_the_frame_drawn_afresh() {
    // One thread (`render_into`), and tiles on two and three threads, which clear by tile.
    for threads in [1, 2, 3] {
        frames_into_one_target(threads);
    }
}

fn frames_into_one_target(threads: usize) {
    let mesh = Mesh::load(&asset("sphere.obj")).unwrap();
    let texture = Texture::load(&asset("bricks.png")).unwrap();
    let height_map = Texture::load(&asset("bricks_height.png")).unwrap();
    let inputs = Inputs { mesh: &mesh, texture: Some(&texture), height_map: Some(&height_map) };
    let mut target = Rendered::empty();
    let mut drawn_nothing = 0;
    for (k, (shader, frame)) in frames().into_iter().enumerate() {
        if threads == 1 {
            render_into(shader, inputs, &frame, &mut target).unwrap();
        } else {
            render_into_threads(shader, inputs, &frame, threads, &mut target).unwrap();
        }
        let fresh = render(shader, inputs, &frame).unwrap();
        let (w, h) = (frame.width, frame.height);
        let what = format!("{threads} threads, frame {k} ({} at {}°, {w}x{h})", shader.name(), frame.angle);
        assert_eq!(target.stats, fresh.stats, "{what}: stats");
        let (a, b) = (bits(&target.framebuffer), bits(&fresh.framebuffer));
        assert_eq!(a.1.len(), b.1.len(), "{what}: size");
        let first = (0..a.1.len()).find(|&i| a.0[i] != b.0[i] || a.1[i] != b.1[i] || a.2[i] != b.2[i]);
        assert!(first.is_none(), "{what}: pixel {first:?} differs from a fresh render");
        drawn_nothing += (fresh.framebuffer.covered_count() == 0) as usize;
    }
    // The frames must really move the model: one covers nothing, the others a good part.
    assert_eq!(drawn_nothing, 1, "exactly one frame has the model out of view");
}
