//! Deserialization through checked constructors: a type whose values must satisfy an
//! invariant is read into a mirror of its fields (unknown fields rejected, so a typo is an
//! error, not a default) and built by its constructor, whose error becomes serde's.

/// Declares the mirror struct `$fields` of `$ty` (behind the calling crate's `serde`
/// feature) and `TryFrom<$fields> for $ty` building the value with `$build` (an expression
/// of the mirror `$f` returning `Result<$ty, $err>`). Use with
/// `#[serde(try_from = "$fields")]` on `$ty`. The error type `$err` defaults to
/// [`KinematicsError`](crate::KinematicsError); the crates above this one name their own:
///
/// ```ignore
/// pkm_kinematics::deserialize_through!(
///     ActuatorLimits,
///     ActuatorLimitsFields { rate: [f64; 3], torque: [f64; 3] },
///     PathPlaceError,
///     |f| ActuatorLimits::new(f.rate, f.torque)
/// );
/// ```
#[macro_export]
macro_rules! deserialize_through {
    ($ty:ty, $fields:ident { $($name:ident : $fty:ty),* $(,)? }, |$f:ident| $build:expr) => {
        $crate::deserialize_through!(
            $ty, $fields { $($name: $fty),* }, $crate::KinematicsError, |$f| $build
        );
    };
    ($ty:ty, $fields:ident { $($name:ident : $fty:ty),* $(,)? }, $err:ty, |$f:ident| $build:expr) => {
        #[cfg(feature = "serde")]
        #[derive(serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        struct $fields {
            $($name: $fty),*
        }

        #[cfg(feature = "serde")]
        impl TryFrom<$fields> for $ty {
            type Error = $err;
            fn try_from($f: $fields) -> ::std::result::Result<Self, $err> {
                $build
            }
        }
    };
}
