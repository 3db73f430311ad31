//! `sin` and `cos` for the simulation, without libm's large-argument
//! reduction.
//!
//! Rust's `f64::sin`/`f64::cos` compile, on wasm32, to the libm port of
//! FreeBSD's msun (musl's), whose argument reduction has three paths: a
//! Cody–Waite reduction by a 33 + 33 + 33-bit π/2 for `|x| < 2^20 π/2`
//! (about 1.6e6), and for larger arguments `__rem_pio2_large`, a Payne–Hanek
//! reduction with a 1 584-bit table of 2/π: 5.1 KB of the 88 KB download.
//!
//! [`sin_cos`] is that same code, constant for constant and operation for
//! operation, for every `|x| < 2^20 π/2`, so on wasm32 it returns exactly
//! what `(x.sin(), x.cos())` returned there (a test checks it bit for bit
//! against the `libm` crate). Only larger arguments differ: they are reduced
//! by a triple-double π/2 with exact products ([`two_prod`]), accurate to
//! about 1e-32 rad absolute up to `|x| = 2^53` (rather than to the last bit
//! of `y` in every case, which only matters where `x` lies within 1e-16 of a
//! multiple of π/2 and `sin x` itself is that small). The drum angle keeps
//! below 2^20 π/2 in all but long runs (1.6e6 rad is 160 s at the top drum
//! speed, 4 h at the default 1000 rpm), and is a double-double there anyway, whose
//! low part is added by [`crate::spin::Angle::sin_cos`] as before.
//!
//! Natively the simulation uses this too (not glibc's `sin`), so that the
//! native tests check the very arithmetic the browser runs.
//!
//! The kernels and the medium-size reduction are from the `libm` crate
//! (MIT/Apache-2.0), a port of FreeBSD's msun, which carries this notice:
//!
//! ```text
//! Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
//!
//! Developed at SunPro, a Sun Microsystems, Inc. business.
//! Permission to use, copy, modify, and distribute this
//! software is freely granted, provided that this notice
//! is preserved.
//! ```
//!
//! (`__rem_pio2` optimized by Bruce D. Evans.)

use crate::spin::{two_prod, two_sum};

/// `1.5 / ε`: adding and subtracting it rounds to an integer.
const TO_INT: f64 = 1.5 / f64::EPSILON;
/// 53 bits of 2/π.
const INV_PIO2: f64 = std::f64::consts::FRAC_2_PI;
/// The first 33 bits of π/2.
const PIO2_1: f64 = f64::from_bits(0x3FF9_21FB_5440_0000);
/// π/2 − PIO2_1.
const PIO2_1T: f64 = f64::from_bits(0x3DD0_B461_1A62_6331);
/// The second 33 bits of π/2.
const PIO2_2: f64 = f64::from_bits(0x3DD0_B461_1A60_0000);
/// π/2 − (PIO2_1 + PIO2_2).
const PIO2_2T: f64 = f64::from_bits(0x3BA3_198A_2E03_7073);
/// The third 33 bits of π/2.
const PIO2_3: f64 = f64::from_bits(0x3BA3_198A_2E00_0000);
/// π/2 − (PIO2_1 + PIO2_2 + PIO2_3).
const PIO2_3T: f64 = f64::from_bits(0x397B_839A_2520_49C1);

/// π/2 as a sum of three doubles (to 5.6e-50).
const PIO2: [f64; 3] =
    [std::f64::consts::FRAC_PI_2, f64::from_bits(0x3C91_A626_3314_5C07), f64::from_bits(0xB91F_1976_B7ED_8FBC)];

/// `(sin x, cos x)`, each within an ulp (see the module docs). NaN for
/// ±∞ and NaN.
pub fn sin_cos(x: f64) -> (f64, f64) {
    let ix = (x.to_bits() >> 32) as u32 & 0x7fff_ffff;
    if ix <= 0x3fe9_21fb {
        // |x| ≲ π/4: no reduction. The thresholds are sin's and cos's own.
        let s = if ix < 0x3e50_0000 { x } else { k_sin(x, 0.0, false) };
        let c = if ix < 0x3e46_a09e { 1.0 } else { k_cos(x, 0.0) };
        return (s, c);
    }
    if ix >= 0x7ff0_0000 {
        #[allow(clippy::eq_op)] // NaN from ±∞ and NaN, as libm has it
        let nan = x - x;
        return (nan, nan);
    }
    let (n, y0, y1) = if ix < 0x4139_21fb { rem_pio2(x, ix) } else { rem_pio2_dd(x) };
    let (s, c) = (k_sin(y0, y1, true), k_cos(y0, y1));
    match n & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

/// `sin(x + y)` for `|x| ≲ π/4` and `|y|` below an ulp of `x` (`tail`:
/// whether `y` is there at all). Inlined: the wasm build is optimised for
/// size, and as calls the kernels made a spin-up's substeps (eight `sin_cos`
/// each) a fifth slower than with libm's (built for speed); inlined, 3 %.
#[inline(always)]
fn k_sin(x: f64, y: f64, tail: bool) -> f64 {
    const S1: f64 = f64::from_bits(0xBFC5_5555_5555_5549);
    const S2: f64 = f64::from_bits(0x3F81_1111_1110_F8A6);
    const S3: f64 = f64::from_bits(0xBF2A_01A0_19C1_61D5);
    const S4: f64 = f64::from_bits(0x3EC7_1DE3_57B1_FE7D);
    const S5: f64 = f64::from_bits(0xBE5A_E5E6_8A2B_9CEB);
    const S6: f64 = f64::from_bits(0x3DE5_D93A_5ACF_D57C);
    let z = x * x;
    let w = z * z;
    let r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    let v = z * x;
    if tail {
        x - ((z * (0.5 * y - v * r) - y) - v * S1)
    } else {
        x + v * (S1 + z * r)
    }
}

/// `cos(x + y)` for `|x| ≲ π/4` and `|y|` below an ulp of `x` (inlined, as
/// [`k_sin`]).
#[inline(always)]
fn k_cos(x: f64, y: f64) -> f64 {
    const C1: f64 = f64::from_bits(0x3FA5_5555_5555_554C);
    const C2: f64 = f64::from_bits(0xBF56_C16C_16C1_5177);
    const C3: f64 = f64::from_bits(0x3EFA_01A0_19CB_1590);
    const C4: f64 = f64::from_bits(0xBE92_7E4F_809C_52AD);
    const C5: f64 = f64::from_bits(0x3E21_EE9E_BDB4_B1C4);
    const C6: f64 = f64::from_bits(0xBDA8_FAE9_BE88_38D4);
    let z = x * x;
    let w = z * z;
    let r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    w + (((1.0 - w) - hz) + (z * r - x * y))
}

/// `x = n π/2 + y0 + y1` for `π/4 ≲ |x| < 2^20 π/2` (`ix`: the high word of
/// `|x|`): msun's `__rem_pio2` without its large-argument branch.
fn rem_pio2(x: f64, ix: u32) -> (i32, f64, f64) {
    let positive = x.to_bits() >> 63 == 0;
    // Within 9π/4, one subtraction of k·PIO2_1 (good to 85 bits) unless x
    // is near a multiple of π/2, where the general case cancels carefully.
    let near = |k: f64| -> (i32, f64, f64) {
        let k = if positive { k } else { -k };
        let z = x - k * PIO2_1;
        let y0 = z - k * PIO2_1T;
        (k as i32, y0, (z - y0) - k * PIO2_1T)
    };
    if ix <= 0x400f_6a7a {
        // |x| ≲ 5π/4
        if (ix & 0xfffff) == 0x921fb {
            return medium(x, ix); // |x| ≈ π/2 or π
        }
        return near(if ix <= 0x4002_d97c { 1.0 } else { 2.0 });
    }
    if ix <= 0x401c_463b {
        // |x| ≲ 9π/4
        if ix <= 0x4015_fdbc {
            if ix == 0x4012_d97c {
                return medium(x, ix); // |x| ≈ 3π/2
            }
            return near(3.0);
        }
        if ix == 0x4019_21fb {
            return medium(x, ix); // |x| ≈ 2π
        }
        return near(4.0);
    }
    medium(x, ix)
}

/// msun's medium case: `n = rint(x · 2/π)`, then `x − n π/2` by one, two or
/// three 33-bit pieces of π/2, as many as the cancellation needs.
fn medium(x: f64, ix: u32) -> (i32, f64, f64) {
    let f_n = (x * INV_PIO2 + TO_INT) - TO_INT;
    let n = f_n as i32;
    let mut r = x - f_n * PIO2_1;
    let mut w = f_n * PIO2_1T; // good to 85 bits
    let mut y0 = r - w;
    let ex = (ix >> 20) as i32;
    let ey = (y0.to_bits() >> 52) as i32 & 0x7ff;
    if ex - ey > 16 {
        // good to 118 bits
        let t = r;
        w = f_n * PIO2_2;
        r = t - w;
        w = f_n * PIO2_2T - ((t - r) - w);
        y0 = r - w;
        let ey = (y0.to_bits() >> 52) as i32 & 0x7ff;
        if ex - ey > 49 {
            // good to 151 bits, which covers every double
            let t = r;
            w = f_n * PIO2_3;
            r = t - w;
            w = f_n * PIO2_3T - ((t - r) - w);
            y0 = r - w;
        }
    }
    (n, y0, (r - y0) - w)
}

/// `x = n π/2 + y0 + y1` for `|x| ≥ 2^20 π/2`, with `n = rint(x · 2/π)` and
/// `x − n (P1 + P2 + P3)` formed with exact products and sums (the π/2 of
/// [`PIO2`]): about 1e-32 absolute while `x < 2^53`. Each pass leaves
/// `|y| ≤ π/4 + |x| 2^-52`, so a second pass (from `2^52` on) or a third
/// brings it within π/4; after that the result is what the doubles allow.
fn rem_pio2_dd(x: f64) -> (i32, f64, f64) {
    let (mut hi, mut lo, mut n) = (x, 0.0, 0.0);
    for _ in 0..3 {
        if hi.abs() <= std::f64::consts::FRAC_PI_4 {
            break;
        }
        let f = (hi * INV_PIO2).round_ties_even();
        let (p1, e1) = two_prod(f, PIO2[0]);
        let (p2, e2) = two_prod(f, PIO2[1]);
        // hi − p1 is exact (Sterbenz: p1 is within a factor 2 of hi).
        let (a, ea) = two_sum(hi - p1, -e1);
        let (b, eb) = two_sum(a, -p2);
        let (s, e) = two_sum(b, (((ea + eb) - e2) - f * PIO2[2]) + lo);
        (hi, lo) = (s, e);
        // The quadrant, f mod 4 (exact: f is an integer).
        n += f - 4.0 * (0.25 * f).trunc();
    }
    (n as i32, hi, lo)
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    /// A simple, seeded uniform generator on [0, 1).
    fn uniform(state: &mut u64) -> f64 {
        *state = state.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        (*state >> 11) as f64 / (1u64 << 53) as f64
    }

    #[test]
    fn is_libm_bit_for_bit_below_2_20_pi_2() {
        // What wasm32's f64::sin and f64::cos compile to (the libm crate), for
        // random arguments across every binade up to 2^20 π/2, both signs,
        // and near the multiples of π/2 where the reduction cancels.
        let mut state = 7;
        let mut args: Vec<f64> = vec![0.0, -0.0, 1e-300, 5e-324, 1e-9, 0.785];
        args.extend([std::f64::consts::FRAC_PI_4, std::f64::consts::FRAC_PI_2, std::f64::consts::PI]);
        for _ in 0..400_000 {
            let e = -30.0 + 51.0 * uniform(&mut state);
            let x = e.exp2() * (1.0 + uniform(&mut state));
            args.push(if uniform(&mut state) < 0.5 { x } else { -x });
        }
        for k in 1..2000 {
            let m = f64::from(k) * std::f64::consts::FRAC_PI_2;
            for d in [-3, -1, 0, 1, 2, 5] {
                args.push(f64::from_bits((m.to_bits() as i64 + d) as u64));
            }
        }
        for x in args.into_iter().filter(|x| x.abs() < 1.6e6) {
            let (s, c) = sin_cos(x);
            assert_eq!((s.to_bits(), c.to_bits()), (libm::sin(x).to_bits(), libm::cos(x).to_bits()), "x = {x:e}");
        }
    }

    #[test]
    fn large_arguments_are_reduced_to_the_last_bits() {
        // Against libm's Payne–Hanek reduction: within an ulp of the result
        // plus 1e-31 absolute, from 2^20 π/2 to 2^60.
        let mut state = 11;
        for _ in 0..200_000 {
            let x = (20.7 + 39.3 * uniform(&mut state)).exp2() * if uniform(&mut state) < 0.5 { 1.0 } else { -1.0 };
            let (s, c) = sin_cos(x);
            let (ws, wc) = (libm::sin(x), libm::cos(x));
            for (got, want) in [(s, ws), (c, wc)] {
                let tolerance = f64::EPSILON * want.abs() + 1e-31;
                assert!((got - want).abs() <= tolerance, "x = {x:e}: {got:e} vs {want:e}");
            }
        }
        for x in [1e9, 123_456_789.123, 3.6e7 + 1.0 / 3.0, 1e15 + 0.5, 2f64.powi(62)] {
            let (s, c) = sin_cos(x);
            assert!((s - libm::sin(x)).abs() <= 2e-16 && (c - libm::cos(x)).abs() <= 2e-16, "x = {x:e}");
        }
    }

    #[test]
    fn non_finite_arguments_give_nan() {
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let (s, c) = sin_cos(x);
            assert!(s.is_nan() && c.is_nan());
        }
    }
}
