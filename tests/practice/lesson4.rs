//! Lesson 4's mistakes: Blinn-Phong terms as students get them wrong, each written out by
//! hand, and the hint each must get.

use glam::Vec3;
use tutor::learner::Functions;
use tutor::shading::Light;

use super::{assert_caught, assert_each_named, wrong};

fn diffuse_no_clamp(kd: Vec3, light: &Light, p: Vec3, n: Vec3) -> Vec3 {
    let d = light.position - p;
    kd * light.intensity / d.length_squared() * n.dot(d.normalize())
}

pub fn diffuse_over_r(kd: Vec3, light: &Light, p: Vec3, n: Vec3) -> Vec3 {
    let d = light.position - p;
    kd * light.intensity / d.length() * n.dot(d.normalize()).max(0.0)
}

fn specular_half_not_normalized(ks: Vec3, e: f32, light: &Light, p: Vec3, n: Vec3, eye: Vec3) -> Vec3 {
    let d = light.position - p;
    let h = d.normalize() + (eye - p).normalize();
    ks * light.intensity / d.length_squared() * n.dot(h).max(0.0).powf(e)
}

fn specular_phong(ks: Vec3, e: f32, light: &Light, p: Vec3, n: Vec3, eye: Vec3) -> Vec3 {
    let d = light.position - p;
    let l = d.normalize();
    let r = 2.0 * n.dot(l) * n - l;
    ks * light.intensity / d.length_squared() * r.dot((eye - p).normalize()).max(0.0).powf(e)
}

#[test]
fn lesson4_catches_a_missing_max() {
    assert_caught(
        "lesson4",
        Functions { diffuse: Some(diffuse_no_clamp), ..wrong("no max") },
        "missing max(0, ·)",
    );
}

#[test]
fn lesson4_catches_r_instead_of_r_squared() {
    assert_caught(
        "lesson4",
        Functions { diffuse: Some(diffuse_over_r), ..wrong("I/r") },
        "divided by r instead of r²",
    );
}

#[test]
fn lesson4_catches_an_unnormalized_half_vector() {
    assert_caught(
        "lesson4",
        Functions { specular: Some(specular_half_not_normalized), ..wrong("l + v") },
        "not normalized",
    );
}

#[test]
fn lesson4_catches_phong_instead_of_blinn_phong() {
    assert_caught(
        "lesson4",
        Functions { specular: Some(specular_phong), ..wrong("phong") },
        "reflect vector",
    );
}

fn specular_view_flipped(ks: Vec3, e: f32, light: &Light, p: Vec3, n: Vec3, eye: Vec3) -> Vec3 {
    let d = light.position - p;
    let h = (d.normalize() + (p - eye).normalize()).normalize();
    ks * light.intensity / d.length_squared() * n.dot(h).max(0.0).powf(e)
}

#[test]
fn lesson4_catches_the_view_vector_pointing_away_from_the_eye() {
    assert_caught(
        "lesson4",
        Functions { specular: Some(specular_view_flipped), ..wrong("p − eye") },
        "toward the eye",
    );
}

fn ambient_without_ia(ka: Vec3, _ia: Vec3) -> Vec3 {
    ka
}

fn ambient_added(ka: Vec3, ia: Vec3) -> Vec3 {
    ka + ia
}

fn ambient_with_the_courses_intensity(ka: Vec3, _ia: Vec3) -> Vec3 {
    // amb_light_intensity{10, 10, 10}, copied from the course's main.cpp.
    ka * Vec3::new(10.0, 10.0, 10.0)
}

fn specular_over_r(ks: Vec3, e: f32, light: &Light, p: Vec3, n: Vec3, eye: Vec3) -> Vec3 {
    let d = light.position - p;
    let h = (d.normalize() + (eye - p).normalize()).normalize();
    ks * light.intensity / d.length() * n.dot(h).max(0.0).powf(e)
}

fn diffuse_no_falloff(kd: Vec3, light: &Light, p: Vec3, n: Vec3) -> Vec3 {
    kd * light.intensity * n.dot((light.position - p).normalize()).max(0.0)
}

fn specular_no_falloff(ks: Vec3, e: f32, light: &Light, p: Vec3, n: Vec3, eye: Vec3) -> Vec3 {
    let h = ((light.position - p).normalize() + (eye - p).normalize()).normalize();
    ks * light.intensity * n.dot(h).max(0.0).powf(e)
}

fn diffuse_light_not_normalized(kd: Vec3, light: &Light, p: Vec3, n: Vec3) -> Vec3 {
    let l = light.position - p;
    kd * light.intensity / l.length_squared() * n.dot(l).max(0.0)
}

fn specular_light_not_normalized(ks: Vec3, e: f32, light: &Light, p: Vec3, n: Vec3, eye: Vec3) -> Vec3 {
    let l = light.position - p;
    let h = (l + (eye - p).normalize()).normalize();
    ks * light.intensity / l.length_squared() * n.dot(h).max(0.0).powf(e)
}

fn specular_view_not_normalized(ks: Vec3, e: f32, light: &Light, p: Vec3, n: Vec3, eye: Vec3) -> Vec3 {
    let l = light.position - p;
    let h = (l.normalize() + (eye - p)).normalize();
    ks * light.intensity / l.length_squared() * n.dot(h).max(0.0).powf(e)
}

fn specular_half_is_light(ks: Vec3, e: f32, light: &Light, p: Vec3, n: Vec3, _eye: Vec3) -> Vec3 {
    let l = light.position - p;
    ks * light.intensity / l.length_squared() * n.dot(l.normalize()).max(0.0).powf(e)
}

fn specular_without_exponent(ks: Vec3, _e: f32, light: &Light, p: Vec3, n: Vec3, eye: Vec3) -> Vec3 {
    let l = light.position - p;
    let h = (l.normalize() + (eye - p).normalize()).normalize();
    ks * light.intensity / l.length_squared() * n.dot(h).max(0.0)
}

fn specular_with_the_courses_exponent(ks: Vec3, _e: f32, light: &Light, p: Vec3, n: Vec3, eye: Vec3) -> Vec3 {
    let l = light.position - p;
    let h = (l.normalize() + (eye - p).normalize()).normalize();
    ks * light.intensity / l.length_squared() * n.dot(h).max(0.0).powf(150.0)
}

fn diffuse_light_flipped(kd: Vec3, light: &Light, p: Vec3, n: Vec3) -> Vec3 {
    let l = p - light.position;
    kd * light.intensity / l.length_squared() * n.dot(l.normalize()).max(0.0)
}

fn specular_light_flipped(ks: Vec3, e: f32, light: &Light, p: Vec3, n: Vec3, eye: Vec3) -> Vec3 {
    let l = p - light.position;
    let h = (l.normalize() + (eye - p).normalize()).normalize();
    ks * light.intensity / l.length_squared() * n.dot(h).max(0.0).powf(e)
}

fn diffuse_from_the_origin(kd: Vec3, light: &Light, _p: Vec3, n: Vec3) -> Vec3 {
    let l = light.position;
    kd * light.intensity / l.length_squared() * n.dot(l.normalize()).max(0.0)
}

fn specular_from_the_origin(ks: Vec3, e: f32, light: &Light, _p: Vec3, n: Vec3, eye: Vec3) -> Vec3 {
    let l = light.position;
    let h = (l.normalize() + eye.normalize()).normalize();
    ks * light.intensity / l.length_squared() * n.dot(h).max(0.0).powf(e)
}

#[test]
fn lesson4_tells_an_unnormalized_light_vector_from_r_instead_of_r_squared() {
    assert_caught(
        "lesson4",
        Functions {
            diffuse: Some(diffuse_light_not_normalized),
            specular: Some(specular_light_not_normalized),
            ..wrong("l = light − p")
        },
        "l is not normalized",
    );
}

#[test]
fn each_lesson4_mistake_gets_its_own_hint_and_no_other() {
    let a = |f: fn(Vec3, Vec3) -> Vec3, label| Functions { ambient: Some(f), ..wrong(label) };
    let d = |f: fn(Vec3, &Light, Vec3, Vec3) -> Vec3, label| Functions { diffuse: Some(f), ..wrong(label) };
    let s = |f: fn(Vec3, f32, &Light, Vec3, Vec3, Vec3) -> Vec3, label| Functions {
        specular: Some(f),
        ..wrong(label)
    };
    // A mistake in l or in the falloff is made in both terms.
    let both = |d: fn(Vec3, &Light, Vec3, Vec3) -> Vec3,
                s: fn(Vec3, f32, &Light, Vec3, Vec3, Vec3) -> Vec3,
                label| { Functions { diffuse: Some(d), specular: Some(s), ..wrong(label) } };
    assert_each_named(
        "lesson4",
        &[
            (a(ambient_without_ia, "La = ka"), "Ia is missing"),
            (a(ambient_added, "ka + Ia"), "added instead of multiplied"),
            (a(ambient_with_the_courses_intensity, "Ia = 10"), "the course's Ia"),
            (d(diffuse_no_clamp, "no max"), "missing max(0, ·)"),
            (both(diffuse_over_r, specular_over_r, "I/r"), "divided by r instead of r²"),
            (both(diffuse_no_falloff, specular_no_falloff, "I"), "no falloff"),
            (
                both(diffuse_light_not_normalized, specular_light_not_normalized, "l = light − p"),
                "l is not normalized",
            ),
            (both(diffuse_light_flipped, specular_light_flipped, "l = p − light"), "l points from the light"),
            (
                both(diffuse_from_the_origin, specular_from_the_origin, "from the origin"),
                "measured from the origin",
            ),
            (s(specular_half_not_normalized, "h = l + v"), "h = l + v not normalized"),
            (s(specular_view_not_normalized, "v = eye − p"), "v is not normalized"),
            (s(specular_phong, "Phong"), "reflect vector"),
            (s(specular_half_is_light, "h = l"), "h built from l alone"),
            (s(specular_view_flipped, "v = p − eye"), "v points from the eye to the point"),
            (s(specular_without_exponent, "no power"), "the exponent p is missing"),
            (s(specular_with_the_courses_exponent, "p = 150"), "fixed to 150"),
        ],
    );
}

#[test]
fn lesson4_names_both_mistakes_that_one_diffuse_cannot_tell_apart() {
    // kd·(I/r²)·(n·(light − p)) = kd·(I/r)·(n·l): with a right specular nothing says which.
    let only_diffuse = Functions { diffuse: Some(diffuse_over_r), ..wrong("I/r in diffuse only") };
    let (_, hint) = super::first_hint("lesson4", only_diffuse).unwrap();
    assert!(hint.contains("divided by r instead of r²") && hint.contains("l is not normalized"), "{hint}");
}
