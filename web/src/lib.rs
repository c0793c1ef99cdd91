//! The tutor's core for the browser: a small `extern "C"` API over [`app::App`] for
//! `wasm32-unknown-unknown`, read by the page's JavaScript (`web/site/tutor.js`). No
//! wasm-bindgen: numbers go in, and a pointer and a length come out for the page to copy the
//! bytes from the module's memory.
//!
//! Every call takes the handle `tutor_new` gave. Calls that can fail return 1 on success and
//! 0 on failure, with the message in the text (`tutor_text`, `tutor_text_len`).

pub mod app;

use app::{interpolation, shader, App};

/// The page's scene, or null when the embedded assets do not load (they always do).
#[no_mangle]
pub extern "C" fn tutor_new() -> *mut App {
    match App::new() {
        Ok(app) => Box::into_raw(Box::new(app)),
        Err(_) => std::ptr::null_mut(),
    }
}

/// The handle as a reference. The page passes back only what `tutor_new` returned, and calls
/// one function at a time (JavaScript on the page's one thread).
fn with<T>(app: *mut App, f: impl FnOnce(&mut App) -> T) -> T {
    // SAFETY: `app` came from `Box::into_raw` in `tutor_new` and is never freed; the module is
    // single-threaded, so no other reference is alive during the call.
    f(unsafe { &mut *app })
}

/// 1 after `f` succeeded, else 0 with the error in the text.
fn status(app: &mut App, result: tutor::Result<()>) -> u32 {
    match result {
        Ok(()) => 1,
        Err(e) => {
            app.text = e.to_string();
            0
        }
    }
}

/// Draws model `k` from now on: 0 the sphere (`tutor render`'s scene), 1 the cube.
#[no_mangle]
pub extern "C" fn tutor_set_model(app: *mut App, k: u32) {
    with(app, |a| a.set_model(k))
}

/// Moves the first light to (x, y, z) in view space and sets kh, kn and the exponent.
#[no_mangle]
pub extern "C" fn tutor_set_params(app: *mut App, x: f32, y: f32, z: f32, kh: f32, kn: f32, exponent: f32) {
    with(app, |a| a.set_params([x, y, z], kh, kn, exponent))
}

/// Renders `tutor render --shader S --interp I --angle A --size WxH` (shader 0–4 in the
/// assignment's order, interp 0 naive, 1 correct) into the RGBA buffer.
#[no_mangle]
pub extern "C" fn tutor_render(app: *mut App, shader_k: u32, interp: u32, angle: f32, w: u32, h: u32) -> u32 {
    with(app, |a| {
        let result = match shader(shader_k) {
            Some(s) => {
                let frame = a.frame((w, h), angle, interpolation(interp));
                a.render(s, frame)
            }
            None => Err(tutor::TutorError::Invalid(format!("no shader {shader_k}"))),
        };
        status(a, result)
    })
}

/// The naive-vs-correct error map of the frame into the RGBA buffer, its numbers as JSON in
/// the text.
#[no_mangle]
pub extern "C" fn tutor_error_map(app: *mut App, shader_k: u32, angle: f32, w: u32, h: u32) -> u32 {
    with(app, |a| {
        let result = match shader(shader_k) {
            Some(s) => {
                let frame = a.frame((w, h), angle, interpolation(1));
                a.error_map(s, frame)
            }
            None => Err(tutor::TutorError::Invalid(format!("no shader {shader_k}"))),
        };
        status(a, result)
    })
}

/// The trace of image pixel (x, y) of the frame `tutor_render` draws with the same numbers, as
/// `tutor trace --json` writes it, into the text.
#[no_mangle]
pub extern "C" fn tutor_trace(
    app: *mut App,
    shader_k: u32,
    interp: u32,
    angle: f32,
    w: u32,
    h: u32,
    x: u32,
    y: u32,
) -> u32 {
    with(app, |a| {
        let result = match shader(shader_k) {
            Some(s) => {
                let frame = a.frame((w, h), angle, interpolation(interp));
                a.trace(s, frame, (x, y))
            }
            None => Err(tutor::TutorError::Invalid(format!("no shader {shader_k}"))),
        };
        status(a, result)
    })
}

/// Where the RGBA bytes of the last picture start.
#[no_mangle]
pub extern "C" fn tutor_rgba(app: *mut App) -> *const u8 {
    with(app, |a| a.rgba.as_ptr())
}

/// How many RGBA bytes there are.
#[no_mangle]
pub extern "C" fn tutor_rgba_len(app: *mut App) -> u32 {
    with(app, |a| a.rgba.len() as u32)
}

/// Where the UTF-8 text starts.
#[no_mangle]
pub extern "C" fn tutor_text(app: *mut App) -> *const u8 {
    with(app, |a| a.text.as_ptr())
}

/// How many bytes the text has.
#[no_mangle]
pub extern "C" fn tutor_text_len(app: *mut App) -> u32 {
    with(app, |a| a.text.len() as u32)
}
