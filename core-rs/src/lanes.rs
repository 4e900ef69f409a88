//! Two `f64` lanes computed together: the arithmetic of [`crate::pair_pyramid`],
//! which evaluates the spline's pyramid for two samples at once.
//!
//! On `wasm32` built with `simd128` (scripts/build-core.mjs) a lane pair is one
//! `v128` and every operation one SIMD instruction; elsewhere (native tests,
//! benchmarks) it is a `[f64; 2]` with the same operations lane by lane. Both
//! are IEEE 754 operations without fused multiply-add, so the two builds give
//! bit-identical results and the native tests cover the wasm arithmetic.
//!
//! * [`F2`]: two `f64`s; `+ − × ÷`, `sqrt`, `abs`, comparisons giving an [`M2`].
//! * [`M2`]: a per-lane mask (all bits set or clear); `&`, `|`, `!`, `all`, `any`;
//!   [`F2::select`] picks lanes by it.
//! * [`U2`]: the same bits as two `u64`s, for the exponent tricks of `crate::lane_math`.

use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod imp {
    use core::arch::wasm32::{
        f64x2, f64x2_abs, f64x2_add, f64x2_div, f64x2_eq, f64x2_extract_lane, f64x2_ge, f64x2_gt, f64x2_le, f64x2_lt, f64x2_mul, f64x2_neg,
        f64x2_splat, f64x2_sqrt, f64x2_sub, i64x2_add, i64x2_all_true, i64x2_shl, u64x2, u64x2_extract_lane, u64x2_shr, u64x2_splat, v128,
        v128_and, v128_any_true, v128_bitselect, v128_not, v128_or,
    };

    #[derive(Clone, Copy, Debug)]
    pub struct F2(v128);
    #[derive(Clone, Copy, Debug)]
    pub struct M2(v128);
    #[derive(Clone, Copy, Debug)]
    pub struct U2(v128);

    /// Methods that are one SIMD instruction: `name(self[, other]) -> Out` ↦ `intrinsic`.
    macro_rules! instructions {
        ($($name:ident($($o:ident),*) -> $out:ident = $op:ident;)*) => {$(
            #[inline(always)]
            pub fn $name(self $(, $o: Self)*) -> $out {
                $out($op(self.0 $(, $o.0)*))
            }
        )*};
    }

    impl F2 {
        instructions! {
            add(o) -> F2 = f64x2_add; sub(o) -> F2 = f64x2_sub; mul(o) -> F2 = f64x2_mul; div(o) -> F2 = f64x2_div;
            neg() -> F2 = f64x2_neg; sqrt() -> F2 = f64x2_sqrt; abs() -> F2 = f64x2_abs;
            lt(o) -> M2 = f64x2_lt; le(o) -> M2 = f64x2_le; gt(o) -> M2 = f64x2_gt; ge(o) -> M2 = f64x2_ge; eq(o) -> M2 = f64x2_eq;
        }
        #[inline(always)]
        pub fn new(a: f64, b: f64) -> Self {
            Self(f64x2(a, b))
        }
        #[inline(always)]
        pub fn splat(x: f64) -> Self {
            Self(f64x2_splat(x))
        }
        #[inline(always)]
        pub fn to_array(self) -> [f64; 2] {
            [f64x2_extract_lane::<0>(self.0), f64x2_extract_lane::<1>(self.0)]
        }
        #[inline(always)]
        pub fn select(mask: M2, yes: Self, no: Self) -> Self {
            Self(v128_bitselect(yes.0, no.0, mask.0))
        }
        #[inline(always)]
        pub fn to_bits(self) -> U2 {
            U2(self.0)
        }
        #[inline(always)]
        pub fn from_bits(bits: U2) -> Self {
            Self(bits.0)
        }
    }

    impl M2 {
        instructions! { and(o) -> M2 = v128_and; or(o) -> M2 = v128_or; not() -> M2 = v128_not; }
        #[inline(always)]
        pub fn all(self) -> bool {
            i64x2_all_true(self.0)
        }
        #[inline(always)]
        pub fn any(self) -> bool {
            v128_any_true(self.0)
        }
        #[inline(always)]
        pub fn to_array(self) -> [bool; 2] {
            [u64x2_extract_lane::<0>(self.0) != 0, u64x2_extract_lane::<1>(self.0) != 0]
        }
    }

    impl U2 {
        instructions! { wrapping_add(o) -> U2 = i64x2_add; and(o) -> U2 = v128_and; or(o) -> U2 = v128_or; }
        #[inline(always)]
        pub fn splat(x: u64) -> Self {
            Self(u64x2_splat(x))
        }
        #[inline(always)]
        pub fn new(a: u64, b: u64) -> Self {
            Self(u64x2(a, b))
        }
        #[inline(always)]
        pub fn shl(self, n: u32) -> Self {
            Self(i64x2_shl(self.0, n))
        }
        #[inline(always)]
        pub fn shr(self, n: u32) -> Self {
            Self(u64x2_shr(self.0, n))
        }
        #[inline(always)]
        pub fn to_array(self) -> [u64; 2] {
            [u64x2_extract_lane::<0>(self.0), u64x2_extract_lane::<1>(self.0)]
        }
    }
}

#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
mod imp {
    #[derive(Clone, Copy, Debug)]
    pub struct F2([f64; 2]);
    #[derive(Clone, Copy, Debug)]
    pub struct M2([bool; 2]);
    #[derive(Clone, Copy, Debug)]
    pub struct U2([u64; 2]);

    /// Methods applied lane by lane (lanes of type `T`): `name(self[, other]) -> Out` ↦ `|a[, b]| expression`.
    macro_rules! lanewise {
        ($lane:ty; $($name:ident($($o:ident),*) -> $out:ident = |$a:ident $(, $b:ident)*| $e:expr;)*) => {$(
            #[inline(always)]
            pub fn $name(self $(, $o: Self)*) -> $out {
                let lane = |$a: $lane $(, $b: $lane)*| $e;
                $out([lane(self.0[0] $(, $o.0[0])*), lane(self.0[1] $(, $o.0[1])*)])
            }
        )*};
    }

    impl F2 {
        lanewise! {
            f64;
            add(o) -> F2 = |a, b| a + b; sub(o) -> F2 = |a, b| a - b; mul(o) -> F2 = |a, b| a * b; div(o) -> F2 = |a, b| a / b;
            neg() -> F2 = |a| -a; sqrt() -> F2 = |a| a.sqrt(); abs() -> F2 = |a| a.abs();
            lt(o) -> M2 = |a, b| a < b; le(o) -> M2 = |a, b| a <= b; gt(o) -> M2 = |a, b| a > b; ge(o) -> M2 = |a, b| a >= b;
            eq(o) -> M2 = |a, b| a == b;
        }
        #[inline(always)]
        pub fn new(a: f64, b: f64) -> Self {
            Self([a, b])
        }
        #[inline(always)]
        pub fn splat(x: f64) -> Self {
            Self([x, x])
        }
        #[inline(always)]
        pub fn to_array(self) -> [f64; 2] {
            self.0
        }
        #[inline(always)]
        pub fn select(mask: M2, yes: Self, no: Self) -> Self {
            Self([0, 1].map(|i| if mask.0[i] { yes.0[i] } else { no.0[i] }))
        }
        #[inline(always)]
        pub fn to_bits(self) -> U2 {
            U2(self.0.map(f64::to_bits))
        }
        #[inline(always)]
        pub fn from_bits(bits: U2) -> Self {
            Self(bits.0.map(f64::from_bits))
        }
    }

    impl M2 {
        lanewise! { bool; and(o) -> M2 = |a, b| a & b; or(o) -> M2 = |a, b| a | b; not() -> M2 = |a| !a; }
        #[inline(always)]
        pub fn all(self) -> bool {
            self.0[0] & self.0[1]
        }
        #[inline(always)]
        pub fn any(self) -> bool {
            self.0[0] | self.0[1]
        }
        #[inline(always)]
        pub fn to_array(self) -> [bool; 2] {
            self.0
        }
    }

    impl U2 {
        lanewise! { u64; wrapping_add(o) -> U2 = |a, b| a.wrapping_add(b); and(o) -> U2 = |a, b| a & b; or(o) -> U2 = |a, b| a | b; }
        #[inline(always)]
        pub fn splat(x: u64) -> Self {
            Self([x, x])
        }
        #[inline(always)]
        pub fn new(a: u64, b: u64) -> Self {
            Self([a, b])
        }
        #[inline(always)]
        pub fn shl(self, n: u32) -> Self {
            Self(self.0.map(|a| a << n))
        }
        #[inline(always)]
        pub fn shr(self, n: u32) -> Self {
            Self(self.0.map(|a| a >> n))
        }
        #[inline(always)]
        pub fn to_array(self) -> [u64; 2] {
            self.0
        }
    }
}

pub(crate) use imp::{F2, M2, U2};

impl F2 {
    /// Whether each lane is finite (not ±∞ or NaN).
    #[inline(always)]
    #[must_use]
    pub(crate) fn is_finite(self) -> M2 {
        self.abs().le(Self::splat(f64::MAX))
    }
}

macro_rules! binary_ops {
    ($($trait:ident $method:ident),*) => {$(
        impl $trait for F2 {
            type Output = F2;
            #[inline(always)]
            fn $method(self, o: F2) -> F2 {
                F2::$method(self, o)
            }
        }
        impl $trait<f64> for F2 {
            type Output = F2;
            #[inline(always)]
            fn $method(self, o: f64) -> F2 {
                F2::$method(self, F2::splat(o))
            }
        }
        impl $trait<F2> for f64 {
            type Output = F2;
            #[inline(always)]
            fn $method(self, o: F2) -> F2 {
                F2::$method(F2::splat(self), o)
            }
        }
    )*};
}
binary_ops!(Add add, Sub sub, Mul mul, Div div);

impl Neg for F2 {
    type Output = F2;
    #[inline(always)]
    fn neg(self) -> F2 {
        F2::neg(self)
    }
}

impl BitAnd for M2 {
    type Output = M2;
    #[inline(always)]
    fn bitand(self, o: M2) -> M2 {
        M2::and(self, o)
    }
}

impl BitOr for M2 {
    type Output = M2;
    #[inline(always)]
    fn bitor(self, o: M2) -> M2 {
        M2::or(self, o)
    }
}

impl Not for M2 {
    type Output = M2;
    #[inline(always)]
    fn not(self) -> M2 {
        M2::not(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lanes_are_independent_ieee_operations() {
        let (a, b) = (F2::new(1.5, -2.0), F2::new(0.25, 3.0));
        assert_eq!((a + b).to_array(), [1.75, 1.0]);
        assert_eq!((a - b).to_array(), [1.25, -5.0]);
        assert_eq!((a * b).to_array(), [0.375, -6.0]);
        assert_eq!((a / b).to_array(), [6.0, -2.0 / 3.0]);
        assert_eq!(F2::new(2.0, 9.0).sqrt().to_array(), [2f64.sqrt(), 3.0]);
        assert_eq!((-a).abs().to_array(), [1.5, 2.0]);
        let m = a.lt(b);
        assert_eq!(m.to_array(), [false, true]);
        assert!(m.any() && !m.all() && (!m).any() && (m | !m).all() && !(m & !m).any());
        assert_eq!(F2::select(m, a, b).to_array(), [0.25, -2.0]);
        assert_eq!(F2::new(f64::NAN, f64::INFINITY).is_finite().to_array(), [false, false]);
        assert_eq!(F2::new(f64::MAX, -0.0).is_finite().to_array(), [true, true]);
    }

    #[test]
    fn bits_round_trip_and_shift() {
        let x = F2::new(1.0, -3.5);
        assert_eq!(F2::from_bits(x.to_bits()).to_array(), [1.0, -3.5]);
        let e = x.to_bits().shr(52).and(U2::splat(0x7ff)).to_array();
        assert_eq!(e, [1023, 1024]);
        let two_pow = F2::from_bits(U2::new(1023 + 5, 1023 - 3).shl(52)).to_array();
        assert_eq!(two_pow, [32.0, 0.125]);
        assert_eq!(U2::splat(u64::MAX).wrapping_add(U2::splat(2)).or(U2::new(4, 0)).to_array(), [5, 1]);
    }
}
