//! What the live page holds between calls: the tutor's own scene (the embedded sphere and
//! bricks, as `tutor render` draws without `--data`; or the cube, as with
//! `--model assets/cube.obj`), the last frame and the bytes handed to JavaScript. Every picture comes from `tutor::games101` and every trace from `tutor::trace`,
//! the code `tutor render` and `tutor trace` run.

use tutor::compare::{diff_image, diff_stats};
use tutor::games101::{render_into, render_with, Frame, Inputs, Rendered, Scene, Shader, COURSE};
use tutor::shading::{Light, Material};
use tutor::{assets, Interpolation, Mesh, Reference, Texture};

/// The page's state: the scene's inputs and the memory of the last frame.
pub struct App {
    /// The models the page can show, by [`MODELS`]' names.
    models: Vec<Mesh>,
    /// The one drawn.
    model: usize,
    texture: Texture,
    height_map: Texture,
    rendered: Option<Rendered>,
    /// The other interpolation's frame, for the error map.
    other: Option<Rendered>,
    /// The course's scene with the first light, kh, kn and the exponent the sliders set.
    scene: Scene,
    /// The last picture as RGBA, row 0 at the top.
    pub rgba: Vec<u8>,
    /// The last text: a trace's JSON, the error map's numbers, or an error message.
    pub text: String,
}

/// The models of the page: `sphere.obj`, the scene of `tutor render`, and `cube.obj`, whose
/// big triangles show the naive interpolation's error.
pub const MODELS: [&str; 2] = ["sphere.obj", "cube.obj"];

/// The shader numbered `k` in [`Shader::ALL`]'s order (normal, phong, texture, bump,
/// displacement).
pub fn shader(k: u32) -> Option<Shader> {
    Shader::ALL.get(k as usize).copied()
}

/// `0` naive, anything else perspective-correct (the JavaScript passes "naive" or "correct").
pub fn interpolation(k: u32) -> Interpolation {
    if k == 0 {
        Interpolation::Naive
    } else {
        Interpolation::PerspectiveCorrect
    }
}

impl App {
    /// The tutor's own scene: `assets/sphere.obj`, `bricks.png` and `bricks_height.png`, built
    /// into the module.
    pub fn new() -> tutor::Result<App> {
        Ok(App {
            models: MODELS.iter().map(|name| assets::mesh(name)).collect::<tutor::Result<_>>()?,
            model: 0,
            texture: assets::texture("bricks.png")?,
            height_map: assets::texture("bricks_height.png")?,
            rendered: None,
            other: None,
            scene: COURSE,
            rgba: Vec::new(),
            text: String::new(),
        })
    }

    fn inputs(&self) -> Inputs<'_> {
        Inputs {
            mesh: &self.models[self.model],
            texture: Some(&self.texture),
            height_map: Some(&self.height_map),
        }
    }

    /// Draws model `k` of [`MODELS`] from now on (the sphere when there is no such model).
    pub fn set_model(&mut self, k: u32) {
        self.model = if (k as usize) < self.models.len() { k as usize } else { 0 };
    }

    /// Moves the first light to `position` (view space) and sets kh, kn and the exponent.
    pub fn set_params(&mut self, position: [f32; 3], kh: f32, kn: f32, exponent: f32) {
        let first = Light { position: position.into(), ..COURSE.lights[0] };
        self.scene = Scene {
            lights: [first, COURSE.lights[1]],
            kh,
            kn,
            material: Material { p: exponent, ..COURSE.material },
            ..COURSE
        };
    }

    /// The frame `tutor render --size WxH --angle A --interp I` draws, with the sliders'
    /// scene.
    pub fn frame(&self, (width, height): (u32, u32), angle: f32, interpolation: Interpolation) -> Frame {
        Frame { width, height, angle, interpolation, scene: self.scene, ..Frame::default() }
    }

    /// Renders into the memory of the last frame and leaves its RGBA in [`App::rgba`].
    pub fn render(&mut self, shader: Shader, frame: Frame) -> tutor::Result<()> {
        let memory = self.rendered.take();
        let target = draw(self.inputs(), memory, shader, &frame)?;
        target.framebuffer.write_rgba(&mut self.rgba);
        self.rendered = Some(target);
        Ok(())
    }

    /// The trace of image pixel (x, y) of `frame` as `tutor trace --json` writes it, in
    /// [`App::text`].
    pub fn trace(&mut self, shader: Shader, frame: Frame, (x, y): (u32, u32)) -> tutor::Result<()> {
        let trace = tutor::trace::trace(&Reference, shader, self.inputs(), &frame, (x, y))?;
        self.text = tutor::trace::json(&trace);
        Ok(())
    }

    /// Lesson 3's error map of `frame`: the largest channel difference between its naive and
    /// its perspective-correct render, as `tutor diff` draws it, in [`App::rgba`], and the
    /// numbers in [`App::text`] as JSON.
    pub fn error_map(&mut self, shader: Shader, frame: Frame) -> tutor::Result<()> {
        let naive = Frame { interpolation: Interpolation::Naive, ..frame };
        let correct = Frame { interpolation: Interpolation::PerspectiveCorrect, ..frame };
        let memory = (self.rendered.take(), self.other.take());
        let a = draw(self.inputs(), memory.0, shader, &naive)?;
        let b = draw(self.inputs(), memory.1, shader, &correct)?;
        let (ia, ib) = (a.framebuffer.to_image(), b.framebuffer.to_image());
        let stats = diff_stats(&ia, &ib, 1);
        let map = diff_image(&ia, &ib);
        self.rgba.clear();
        for p in map.pixels() {
            self.rgba.extend_from_slice(&[p.0[0], p.0[1], p.0[2], 255]);
        }
        self.text = format!(
            "{{\"pixels\":{},\"within\":{},\"max\":{},\"max_at\":[{},{}],\"mean\":{}}}",
            stats.pixels,
            stats.share_within_all,
            stats.max_diff,
            stats.max_at.0,
            stats.max_at.1,
            stats.mean_abs
        );
        (self.rendered, self.other) = (Some(a), Some(b));
        Ok(())
    }
}

/// One frame into `memory` when there is one (the draw's scratch and the framebuffer are
/// reused), else into fresh memory.
fn draw(inputs: Inputs, memory: Option<Rendered>, shader: Shader, frame: &Frame) -> tutor::Result<Rendered> {
    // The page's sizes come from a script: the checks of `tutor render --size`.
    if frame.width == 0 || frame.height == 0 {
        return Err(tutor::TutorError::Invalid(format!(
            "a {}x{} frame has no pixels; give a width and a height of at least 1",
            frame.width, frame.height
        )));
    }
    tutor::budget::check_pixels(frame.width, frame.height, "give a smaller width and height")?;
    match memory {
        Some(mut target) => {
            render_into(shader, inputs, frame, &mut target)?;
            Ok(target)
        }
        None => render_with(&Reference, shader, inputs, frame),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rgba_is_the_render_of_the_embedded_sphere_row_0_at_the_top() {
        let mut app = App::new().unwrap();
        let frame = app.frame((64, 48), 140.0, Interpolation::PerspectiveCorrect);
        app.render(Shader::Phong, frame).unwrap();
        let img =
            tutor::games101::render(Shader::Phong, app.inputs(), &frame).unwrap().framebuffer.to_image();
        assert_eq!(app.rgba.len(), 64 * 48 * 4);
        for (p, q) in img.pixels().zip(app.rgba.chunks_exact(4)) {
            assert_eq!([p.0[0], p.0[1], p.0[2], 255], q);
        }
    }

    #[test]
    fn trace_colour_is_the_pixel_rendered() {
        let mut app = App::new().unwrap();
        let frame = app.frame((64, 48), 30.0, Interpolation::Naive);
        app.render(Shader::Texture, frame).unwrap();
        app.trace(Shader::Texture, frame, (32, 24)).unwrap();
        let at = (24 * 64 + 32) * 4;
        let rgb = &app.rgba[at..at + 3];
        assert!(app.text.contains(&format!("\"colour\":[{},{},{}]", rgb[0], rgb[1], rgb[2])), "{}", app.text);
    }

    #[test]
    fn error_map_is_black_where_naive_and_correct_agree() {
        let mut app = App::new().unwrap();
        let frame = app.frame((64, 64), 140.0, Interpolation::PerspectiveCorrect);
        app.error_map(Shader::Texture, frame).unwrap();
        // The corner is background in both frames.
        assert_eq!(&app.rgba[0..4], &[0, 0, 5, 255]);
        assert!(app.text.contains("\"pixels\":4096"), "{}", app.text);
    }

    #[test]
    fn an_empty_or_oversized_frame_is_refused_with_a_message() {
        let mut app = App::new().unwrap();
        let empty = app.render(Shader::Phong, app.frame((0, 64), 140.0, Interpolation::Naive));
        assert!(empty.unwrap_err().to_string().contains("0x64 frame has no pixels"));
        let huge = app.render(Shader::Phong, app.frame((8192, 8192), 140.0, Interpolation::Naive));
        let e = huge.unwrap_err().to_string();
        assert!(e.contains("8192x8192") && e.contains("smaller width and height"), "{e}");
        // The page goes on drawing after a refusal.
        app.render(Shader::Phong, app.frame((16, 16), 140.0, Interpolation::Naive)).unwrap();
        assert_eq!(app.rgba.len(), 16 * 16 * 4);
    }

    #[test]
    fn the_cube_is_the_second_model_and_draws_twelve_triangles() {
        let mut app = App::new().unwrap();
        app.set_model(1);
        let frame = app.frame((64, 64), 140.0, Interpolation::Naive);
        app.render(Shader::Texture, frame).unwrap();
        assert_eq!(app.inputs().mesh.triangles.len(), 12);
        app.set_model(7);
        assert_eq!(app.inputs().mesh.triangles.len(), 2208);
    }

    #[test]
    fn sliders_move_the_highlight_and_the_courses_values_change_nothing() {
        let mut app = App::new().unwrap();
        let frame = app.frame((48, 48), 140.0, Interpolation::PerspectiveCorrect);
        app.render(Shader::Phong, frame).unwrap();
        let before = app.rgba.clone();
        let d = COURSE;
        app.set_params(d.lights[0].position.into(), d.kh, d.kn, d.material.p);
        app.render(Shader::Phong, app.frame((48, 48), 140.0, Interpolation::PerspectiveCorrect)).unwrap();
        assert_eq!(app.rgba, before);
        app.set_params([-20.0, -20.0, 20.0], d.kh, d.kn, d.material.p);
        app.render(Shader::Phong, app.frame((48, 48), 140.0, Interpolation::PerspectiveCorrect)).unwrap();
        assert_ne!(app.rgba, before);
    }
}
