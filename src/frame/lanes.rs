//! Four members at a time: the number type of the buckling member pass.
//!
//! The member pass of the buckling eigen-solver (`super::buckling`) spends its time in a few
//! hundred scalar multiplies and adds per member (rotations, the chain's interior rows, the local
//! Kg products). Its kernels are generic over [`Real`]: `f64` runs one member, [`F4`] four
//! members side by side, one per lane, which the compiler maps onto 256-bit vector instructions.
//! Every [`F4`] operation is the `f64` operation lane by lane (separate multiplies and adds, no
//! fused multiply-add), so each lane gets exactly the bits the `f64` kernel gives that member,
//! whatever the vector width the build uses.

use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// A number the member kernels compute with: one member's `f64`, or [`F4`] for four members.
pub(crate) trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
{
    /// `v` in every lane.
    fn splat(v: f64) -> Self;
    /// The square root, lane by lane.
    fn sqrt(self) -> Self;
    /// Whether every lane is positive and finite.
    fn all_positive(self) -> bool;
    /// Whether every lane is finite.
    fn all_finite(self) -> bool;
}

impl Real for f64 {
    #[inline(always)]
    fn splat(v: f64) -> f64 {
        v
    }

    #[inline(always)]
    fn sqrt(self) -> f64 {
        f64::sqrt(self)
    }

    #[inline(always)]
    fn all_positive(self) -> bool {
        self > 0.0 && self.is_finite()
    }

    #[inline(always)]
    fn all_finite(self) -> bool {
        self.is_finite()
    }
}

/// Four values, one per lane (member).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
#[repr(C, align(32))]
pub(crate) struct F4(pub [f64; 4]);

impl Real for F4 {
    #[inline(always)]
    fn splat(v: f64) -> F4 {
        F4([v; 4])
    }

    #[inline(always)]
    fn sqrt(self) -> F4 {
        F4(self.0.map(f64::sqrt))
    }

    #[inline(always)]
    fn all_positive(self) -> bool {
        self.0.iter().all(|&v| v.all_positive())
    }

    #[inline(always)]
    fn all_finite(self) -> bool {
        self.0.iter().all(|v| v.is_finite())
    }
}

/// `impl $trait for F4` lane by lane with the `f64` operator `$op`, and its assigning form.
macro_rules! lane_op {
    ($trait:ident, $method:ident, $assign:ident, $assign_method:ident, $op:tt) => {
        impl $trait for F4 {
            type Output = F4;
            #[inline(always)]
            fn $method(self, o: F4) -> F4 {
                F4([self.0[0] $op o.0[0], self.0[1] $op o.0[1], self.0[2] $op o.0[2], self.0[3] $op o.0[3]])
            }
        }

        impl $assign for F4 {
            #[inline(always)]
            fn $assign_method(&mut self, o: F4) {
                *self = *self $op o;
            }
        }
    };
}

impl Neg for F4 {
    type Output = F4;
    #[inline(always)]
    fn neg(self) -> F4 {
        F4(self.0.map(|v| -v))
    }
}

lane_op!(Add, add, AddAssign, add_assign, +);
lane_op!(Sub, sub, SubAssign, sub_assign, -);
lane_op!(Mul, mul, MulAssign, mul_assign, *);
lane_op!(Div, div, DivAssign, div_assign, /);

#[cfg(test)]
mod tests {
    use super::*;

    /// Each lane is the `f64` operation, bit for bit (including signed zeros and NaN).
    #[test]
    fn lanes_are_the_scalar_operations() {
        let a = F4([1.5, -0.0, f64::NAN, 1e-300]);
        let b = F4([0.1, 0.0, 2.0, 1e-300]);
        for (got, want) in [
            (a + b, [1.5 + 0.1, -0.0 + 0.0, f64::NAN, 2e-300]),
            (a - b, [1.5 - 0.1, -0.0 - 0.0, f64::NAN, 0.0]),
            (a * b, [1.5 * 0.1, -0.0 * 0.0, f64::NAN, 1e-300 * 1e-300]),
            (a / b, [1.5 / 0.1, f64::NAN, f64::NAN, 1.0]),
            (b.sqrt(), [0.1f64.sqrt(), 0.0, 2.0f64.sqrt(), 1e-300f64.sqrt()]),
            (-a, [-1.5, 0.0, f64::NAN, -1e-300]),
        ] {
            for (g, w) in got.0.iter().zip(want) {
                assert!(g.to_bits() == w.to_bits() || (g.is_nan() && w.is_nan()), "{g} vs {w}");
            }
        }
        let mut c = a;
        c -= b;
        c += b;
        assert_eq!(c.0[0], 1.5 - 0.1 + 0.1);
        assert_eq!(F4::splat(2.0), F4([2.0; 4]));
        assert!(F4([1.0, 2.0, 3.0, 4.0]).all_positive() && !F4([1.0, 2.0, 0.0, 4.0]).all_positive());
        assert!(!F4([1.0, f64::INFINITY, 3.0, 4.0]).all_positive() && !F4([1.0, f64::NAN, 3.0, 4.0]).all_finite());
    }
}
