//! A learner's lesson 1, written (for the tests of `--mine`).

use tutor::learner::prelude::*;

use super::Yours;

impl Lesson1 for Yours {
    fn viewport(width: u32, height: u32) -> Mat4 {
        let (w, h) = (width as f32, height as f32);
        Mat4::from_cols_array_2d(&[
            [w / 2.0, 0.0, 0.0, 0.0],
            [0.0, h / 2.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [w / 2.0, h / 2.0, 0.0, 1.0],
        ])
    }

    fn perspective(fov_y_degrees: f32, aspect: f32, near: f32, far: f32) -> Mat4 {
        let t = near * (fov_y_degrees.to_radians() / 2.0).tan();
        let r = t * aspect;
        let (n, f) = (-near, -far);
        let squish = Mat4::from_cols_array_2d(&[
            [near, 0.0, 0.0, 0.0],
            [0.0, near, 0.0, 0.0],
            [0.0, 0.0, near + far, -1.0],
            [0.0, 0.0, near * far, 0.0],
        ]);
        let scale = Mat4::from_scale(Vec3::new(1.0 / r, 1.0 / t, 2.0 / (f - n)));
        let translate = Mat4::from_translation(Vec3::new(0.0, 0.0, -(n + f) / 2.0));
        scale * translate * squish
    }
}
