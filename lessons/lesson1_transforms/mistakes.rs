//! The mistakes lesson 1's exercise hints recognise in a viewport or projection matrix. Each is
//! recognised by the matrix it produces for the check's own numbers: the whole matrix for a
//! transposed one, else the one row it changes (the bottom row is w, the first two x and y, the
//! third z), so a hint names a mistake only when the learner's matrix has exactly that row.

use glam::{Mat4, Vec3, Vec4};

use crate::practice::suspect;
use crate::stages::{Reference, Stages};
use crate::transform::{orthographic, persp_to_ortho, scale, translate, Frustum};

/// Said when the image comes out upside down.
pub const UPSIDE_DOWN: &str = "upside-down image: NDC y = +1 must go to screen y = H (screen y is up here); the one \
     flip to image rows, row = H − 1 − y, happens when the PNG is written (viewport.rs image_row), so the viewport \
     itself has +H/2, not −H/2";

/// Whether two rows agree to a relative 1e-4 (and are finite).
fn same_row(a: &Vec4, b: &Vec4) -> bool {
    a.is_finite() && (*a - *b).abs().cmple(1e-4 * (Vec4::ONE + b.abs())).all()
}

/// Whether two matrices agree row by row.
fn same_matrix(a: &Mat4, b: &Mat4) -> bool {
    (0..4).all(|i| same_row(&a.row(i), &b.row(i)))
}

/// Whether two pairs of rows agree.
fn same_rows(a: &(Vec4, Vec4), b: &(Vec4, Vec4)) -> bool {
    same_row(&a.0, &b.0) && same_row(&a.1, &b.1)
}

fn row(v: Vec4) -> String {
    format!("({:.4}, {:.4}, {:.4}, {:.4})", v.x, v.y, v.z, v.w)
}

/// The x and y rows of a matrix that scales x by `sx` and y by `sy` and moves them by `tx`, `ty`.
fn xy(sx: f32, tx: f32, sy: f32, ty: f32) -> (Vec4, Vec4) {
    (Vec4::new(sx, 0.0, 0.0, tx), Vec4::new(0.0, sy, 0.0, ty))
}

/// What is wrong with the viewport matrix `m` of a `w`×`h` image.
pub fn viewport_hint(m: &Mat4, w: u32, h: u32) -> String {
    let good = Reference.viewport(w, h);
    if same_matrix(m, &good) {
        return String::new();
    }
    if same_matrix(m, &good.transpose()) {
        return "the viewport matrix came out transposed: the translation (W/2, H/2, 0) belongs in the last column \
                and the bottom row is (0, 0, 0, 1) — glam's from_cols_array_2d takes columns, so a matrix typed row \
                by row into it comes out transposed"
            .into();
    }
    if !same_row(&m.row(3), &Vec4::W) {
        return format!(
            "the bottom row of the viewport matrix must be (0, 0, 0, 1), so that w stays 1; yours is {}",
            row(m.row(3))
        );
    }
    let (wf, hf) = (w as f32, h as f32);
    let rows = (m.row(0), m.row(1));
    let expected = (good.row(0), good.row(1));
    if !same_rows(&rows, &expected) {
        let suspects = [
            (xy(wf / 2.0, wf / 2.0, -hf / 2.0, hf / 2.0), UPSIDE_DOWN),
            (
                xy(wf / 2.0, 0.0, hf / 2.0, 0.0),
                "the translation (W/2, H/2) is missing: NDC (0, 0) must land on the image centre, not the corner, \
                 or three quarters of the picture falls off the image",
            ),
            (xy(hf / 2.0, hf / 2.0, wf / 2.0, wf / 2.0), "W and H are swapped: x spans the width W, y the height H"),
            (
                xy((wf - 1.0) / 2.0, (wf - 1.0) / 2.0, (hf - 1.0) / 2.0, (hf - 1.0) / 2.0),
                "scaled by (W − 1)/2: NDC ±1 are the outer edges of the image, x = 0 and x = W, not the centres of \
                 the end pixels (the centres are at i + ½)",
            ),
            (
                xy(wf, wf, hf, hf),
                "the factor ½ is missing: NDC x runs over [−1, 1], a width of 2, so x_s = (x + 1)·W/2 spans [0, W]",
            ),
        ];
        return suspect(&rows, &expected, &suspects, same_rows).map(str::to_string).unwrap_or_else(|| {
            format!(
                "x_s = (x + 1)·W/2 and y_s = (y + 1)·H/2 (1.6): the first two rows should be {} and {}; yours are {} \
                 and {}",
                row(expected.0),
                row(expected.1),
                row(rows.0),
                row(rows.1)
            )
        });
    }
    let z = m.row(2);
    let course = Vec4::new(0.0, 0.0, (50.0 - 0.1) / 2.0, (50.0 + 0.1) / 2.0);
    let why = if same_row(&z, &course) {
        "yours maps it to [0.1, 50] as the course's framework does, which this tutor's depth test does not need"
    } else if same_row(&z, &Vec4::new(0.0, 0.0, 0.5, 0.5)) {
        "yours maps it to [0, 1] (OpenGL's window depth), which this tutor's depth test does not need"
    } else {
        "the third row is (0, 0, 1, 0)"
    };
    format!(
        "z must pass through unchanged: the depth test compares NDC z (−1 near, +1 far); {why}; your third row is {}",
        row(z)
    )
}

/// The reference's projection and its two factors, `ortho` and the squish `persp→ortho`.
struct Factors {
    p: Mat4,
    ortho: Mat4,
    squish: Mat4,
    f: Frustum,
}

impl Factors {
    fn new(fov: f32, aspect: f32, near: f32, far: f32) -> Factors {
        let f = Frustum::from_fov(fov, aspect, near, far);
        Factors {
            p: Reference.perspective(fov, aspect, near, far),
            ortho: orthographic(&f),
            squish: persp_to_ortho(near, far),
            f,
        }
    }

    /// The squish with its z row (0, 0, a·(n + f), b·n·f).
    fn squish_z(&self, a: f32, b: f32) -> Mat4 {
        let (n, f) = (self.f.near, self.f.far);
        let mut s = self.squish;
        s.z_axis.z = a * (n + f);
        s.w_axis.z = b * n * f;
        s
    }
}

/// What is wrong with the projection `m` of (`fov`, `aspect`, `near`, `far`).
pub fn perspective_hint(m: &Mat4, fov: f32, aspect: f32, near: f32, far: f32) -> String {
    let r = Factors::new(fov, aspect, near, far);
    if same_matrix(m, &r.p) {
        return String::new();
    }
    const TRANSPOSED: &str = "the projection came out transposed: glam's from_cols_array_2d takes columns, so a \
         matrix typed row by row into it is the transpose of the one on paper — write the columns, or transpose it";
    let whole = [
        (r.p.transpose(), TRANSPOSED),
        (r.ortho.transpose() * r.squish.transpose(), TRANSPOSED),
        (
            r.squish * r.ortho,
            "the product is the wrong way round: M_persp = M_ortho · M_persp→ortho, the squish first (a product \
             applies right to left)",
        ),
    ];
    if let Some(hint) = suspect(m, &r.p, &whole, same_matrix) {
        return hint.into();
    }
    let w_row = m.row(3);
    if !same_row(&w_row, &r.p.row(3)) {
        let suspects = [
            (
                Vec4::W,
                "w is 1 for every point, so the divide by w does nothing and there is no perspective: the bottom row \
                 of the squish persp→ortho must be (0, 0, −1, 0), giving w = −z (forcing w to 1 is the course \
                 framework's toVector4() trap)",
            ),
            (
                Vec4::Z,
                "w = z_view, which is negative in front of the camera: the bottom row must be (0, 0, −1, 0) so that \
                 w = −z_view, the (positive) depth; with negative w the divide turns the image by 180° (the course's \
                 upside-down cow) and clipping (−w ≤ z ≤ w) throws everything away",
            ),
        ];
        return suspect(&w_row, &r.p.row(3), &suspects, same_row).map(str::to_string).unwrap_or_else(|| {
            format!(
                "the bottom row, which makes w, must be (0, 0, −1, 0) so that w = −z_view; yours is {}",
                row(w_row)
            )
        });
    }
    let rows = (m.row(0), m.row(1));
    let expected = (r.p.row(0), r.p.row(1));
    if !same_rows(&rows, &expected) {
        // cot(fov/2) is the y scale; the x scale divides it by the aspect.
        let cot = |half_angle: f32| 1.0 / half_angle.tan();
        let c = cot(fov.to_radians() / 2.0);
        let d = |sx: f32, sy: f32| xy(sx, 0.0, sy, 0.0);
        let suspects = [
            (
                d(cot(fov / 2.0) / aspect, cot(fov / 2.0)),
                "the field of view went into tan in degrees: convert it with to_radians() first",
            ),
            (
                d(cot(fov.to_radians()) / aspect, cot(fov.to_radians())),
                "tan(fov) instead of tan(fov/2): t = near·tan(fov/2) is half the height of the near plane",
            ),
            (
                d(c * aspect, c),
                "the aspect is inverted: the frustum is wider than high by W/H, r = t·aspect with aspect = W/H",
            ),
            (
                d(c, c),
                "the aspect is not used: x is scaled like y, so a wide image is stretched sideways — r = t·aspect",
            ),
            (
                d(c, c * aspect),
                "the field of view was taken as horizontal: it is vertical, t = near·tan(fov/2), then r = t·aspect",
            ),
            (
                d(c / aspect / 2.0, c / 2.0),
                "the box is scaled by 1/(r − l) and 1/(t − b): the orthographic scale is 2/(r − l), 2/(t − b), since \
                 the cube [−1, 1] is 2 wide (1.3)",
            ),
            (
                d(c / aspect, -c),
                "upside-down image: the projection, like the viewport, keeps y up — NDC y = +1 is the top of the \
                 near plane (y scale +cot(fov/2)); the one flip to image rows happens when the PNG is written",
            ),
            (
                d(-c / aspect, -c),
                "x and y come out negated, the image turned by 180°: the squish's diagonal is (near, near, …) with \
                 near the positive distance — the course's n on that diagonal is the (negative) z of the near plane",
            ),
            (d(-c / aspect, c), "x comes out negated, the image mirrored left to right: x is scaled by +near/r"),
        ];
        return suspect(&rows, &expected, &suspects, same_rows).map(str::to_string).unwrap_or_else(|| {
            format!(
                "x or y is scaled wrong: the first two rows should be {} and {} (cot(fov/2)/aspect and cot(fov/2)); \
                 yours are {} and {}",
                row(expected.0),
                row(expected.1),
                row(rows.0),
                row(rows.1)
            )
        });
    }
    let z_row = m.row(2);
    let (s, centre) = ortho_parts(&r.f);
    let suspects = [
        (
            -r.p.row(2),
            "depth is reversed: near lands on NDC z = +1 and far on −1, so the depth test (smaller z wins) keeps the \
             far side of the model. The box's z runs from −near to −far: z = −near must map to −1 — the course's \
             framework maps near to +1, and swapping near and far does the same",
        ),
        (
            (r.ortho * r.squish_z(-1.0, -1.0)).row(2),
            "the squish's z row has the wrong signs: with near and far the positive distances it is \
             (0, 0, near + far, near·far), so that z = −near and z = −far stay where they are",
        ),
        (
            (r.ortho * r.squish_z(1.0, -1.0)).row(2),
            "the squish's near·far has the wrong sign: the course's −n·f is for n, f the (negative) z of the planes; \
             with the positive distances the z row is (0, 0, near + far, +near·far)",
        ),
        (
            (scale(s) * r.squish).row(2),
            "the orthographic part has no translation: M_ortho = scale · translate(−centre) moves the box's centre \
             (0, 0, −(near + far)/2) to the origin before scaling it (1.3)",
        ),
        (
            (translate(-centre) * scale(s) * r.squish).row(2),
            "the orthographic part scales before it translates: M_ortho = scale · translate(−centre), so the \
             translation is applied first (a product applies right to left) (1.3)",
        ),
    ];
    let ndc_z = |d: f32| {
        let c = *m * Vec4::new(0.0, 0.0, -d, 1.0);
        c.z / c.w
    };
    suspect(&z_row, &r.p.row(2), &suspects, same_row).map(str::to_string).unwrap_or_else(|| {
        format!(
            "x, y and w are right but z is not: near should land on NDC z = −1 and far on +1, yours give {:.4} and \
             {:.4}; the third row should be {}, yours is {}",
            ndc_z(near),
            ndc_z(far),
            row(r.p.row(2)),
            row(z_row)
        )
    })
}

/// The scale of the orthographic part and the box's centre: `M_ortho = scale(s) · translate(−centre)`.
fn ortho_parts(f: &Frustum) -> (Vec3, Vec3) {
    let centre = Vec3::new(0.0, 0.0, -(f.near + f.far) / 2.0);
    let s = Vec3::new(2.0 / (f.r - f.l), 2.0 / (f.t - f.b), -2.0 / (f.far - f.near));
    (s, centre)
}
