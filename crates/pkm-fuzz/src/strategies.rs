//! The shared input strategies of the fuzz suite: adversarial floats and sizes.
//!
//! Every float strategy mixes the values that break arithmetic ([`SPECIAL`]: NaN, the
//! infinities, the signed zeros, subnormals, `+-1e308`, `f64::MAX`) with ordinary values, so
//! that a case reaches past the first check of an entry point as often as it is stopped
//! there. A test builds its inputs from these, so that one change here sharpens every test.

use proptest::prelude::*;

/// The values that break arithmetic: NaN, the infinities, both zeros, the smallest
/// subnormal and normal numbers, numbers whose square or product overflows, and the extreme
/// finite values.
pub const SPECIAL: [f64; 16] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    0.0,
    -0.0,
    5e-324,
    -5e-324,
    f64::MIN_POSITIVE,
    1e-300,
    1e-12,
    1e154,
    1e308,
    -1e308,
    f64::MAX,
    f64::MIN,
    -1.0,
];

/// One of [`SPECIAL`].
pub fn special() -> impl Strategy<Value = f64> + Clone {
    prop::sample::select(SPECIAL.to_vec())
}

/// A subnormal number of either sign (`0 < |v| < f64::MIN_POSITIVE`).
pub fn subnormal() -> impl Strategy<Value = f64> + Clone {
    (1_u64..(1_u64 << 52), any::<bool>()).prop_map(|(bits, negative)| {
        let v = f64::from_bits(bits);
        if negative { -v } else { v }
    })
}

/// Any float: adversarial ([`special`], [`subnormal`], any bit pattern of a finite number)
/// half of the time, an ordinary value in `[-10, 10]` otherwise.
pub fn float() -> impl Strategy<Value = f64> + Clone {
    prop_oneof![
        3 => special(),
        1 => subnormal(),
        1 => any::<f64>(),
        5 => -10.0..10.0_f64,
    ]
}

/// A float near `valid` (a factor in `[0.5, 2]`) most of the time, any [`float`] otherwise:
/// for a parameter that must pass its constructor often enough to reach the computations.
pub fn near(valid: f64) -> impl Strategy<Value = f64> + Clone {
    prop_oneof![
        3 => (0.5..2.0_f64).prop_map(move |k| k * valid),
        1 => float(),
    ]
}

/// A physical magnitude (a length, a mass, a speed) in `[1e-3, 10]` most of the time, any
/// [`float`] otherwise.
pub fn positive() -> impl Strategy<Value = f64> + Clone {
    prop_oneof![
        3 => 1e-3..10.0_f64,
        1 => float(),
    ]
}

/// An ordinary value in `[lo, hi]` most of the time, any [`float`] otherwise: a pose or a
/// joint position that should often be reachable.
pub fn around(lo: f64, hi: f64) -> impl Strategy<Value = f64> + Clone {
    prop_oneof![
        4 => lo..=hi,
        1 => float(),
    ]
}

/// Three floats drawn from `component`.
pub fn vec3<S>(component: S) -> impl Strategy<Value = [f64; 3]> + Clone
where
    S: Strategy<Value = f64> + Clone,
{
    [component.clone(), component.clone(), component]
}

/// The sizes that break allocation and loops (0, 1, `usize::MAX`, `2^40`, `2^62`) and
/// ordinary ones up to 64. For entry points with a resource budget.
pub fn size() -> impl Strategy<Value = usize> {
    prop_oneof![
        4 => 0_usize..8,
        2 => 8_usize..64,
        1 => prop::sample::select(vec![usize::MAX, 1_usize << 40, 1_usize << 62, 1_000_000_000]),
    ]
}

/// A size from 0 to `max`: for entry points whose work grows with the size and that have no
/// budget of their own (the call's work is then bounded by the test).
pub fn small_size(max: usize) -> impl Strategy<Value = usize> {
    prop_oneof![
        2 => 0_usize..=2,
        3 => 0_usize..=max,
    ]
}

/// A vector of `len` floats drawn from `component`, `len` in `0..=max_len`.
pub fn floats<S>(component: S, max_len: usize) -> impl Strategy<Value = Vec<f64>>
where
    S: Strategy<Value = f64>,
{
    prop::collection::vec(component, 0..=max_len)
}
