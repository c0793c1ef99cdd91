//! Raw buffers as NumPy `.npy` files (through the `npyz` crate), so a learner can load what the
//! rasterizer computed with `numpy.load` and check it against their own numbers.
//!
//! Types are written little-endian (`<f4`, `<i4`) whatever the machine, so `numpy.load` reads them the same everywhere.

use npyz::WriterBuilder;

/// A number type that goes into a `.npy` file with a fixed little-endian dtype.
pub trait Element: npyz::Serialize + Copy {
    /// The NumPy type string, e.g. `<f4`.
    const DTYPE: &'static str;
}

impl Element for f32 {
    const DTYPE: &'static str = "<f4";
}

impl Element for i32 {
    const DTYPE: &'static str = "<i4";
}

/// Encodes `data` (C order: the last index varies fastest) as an array of `shape`.
///
/// ```
/// let bytes = tutor::npy::to_bytes(&[2, 3], &[0i32, 1, 2, 3, 4, 5]);
/// let file = npyz::NpyFile::new(&bytes[..]).unwrap();
/// assert_eq!(file.shape(), &[2, 3]);
/// assert_eq!(file.into_vec::<i32>().unwrap(), vec![0, 1, 2, 3, 4, 5]);
/// ```
///
/// # Panics
/// If `data.len()` is not the product of `shape` (a bug in the caller, not bad input).
pub fn to_bytes<T: Element>(shape: &[u64], data: &[T]) -> Vec<u8> {
    assert_eq!(
        shape.iter().product::<u64>(),
        data.len() as u64,
        "an array of shape {shape:?} needs {} values",
        shape.iter().product::<u64>()
    );
    let dtype = npyz::DType::Plain(T::DTYPE.parse().expect("a valid NumPy type string"));
    let mut bytes = Vec::with_capacity(128 + std::mem::size_of_val(data));
    let mut writer = npyz::WriteOptions::new()
        .dtype(dtype)
        .shape(shape)
        .writer(&mut bytes)
        .begin_nd()
        .expect("writing an .npy header into memory does not fail");
    writer.extend(data.iter().copied()).expect("writing into memory does not fail");
    writer.finish().expect("writing into memory does not fail");
    bytes
}
