//! Stroke awareness: a reference governor that keeps the commanded stance
//! reachable. The controller holds the platform at its reference in the
//! world; when the deck moves further than the legs' stroke can
//! compensate, holding it there would drive legs into their end stops.
//! Instead the reference moves toward the stance that rides with the deck
//! (the home stance in the deck's frame, legs at their home lengths):
//!
//! `r(s) = (1 - s) r_follow + s r_ref`, the attitude by slerp, with the
//! share `s` in [0, 1] kept at the largest value whose stance has every leg
//! within `[stroke_min + margin, stroke_max - margin]` on the measured deck.
//!
//! The share drops at once when the deck demands it (safety first) and
//! recovers at most at `recovery_rate` per second when the motion falls back,
//! so the platform returns to its reference without a step. Without a
//! reachability problem the share stays 1 and the reference is the user's,
//! bit for bit.

use stewart_core::math::{quat_conj, quat_from_rotation_vector, quat_mul, rotation, Quat};
use stewart_core::params::{fail, ParamError};
use stewart_core::physics::geometry::Geometry;
use stewart_core::physics::kinematics::{Legs, Pose};

/// The band the governor keeps the legs in, and how fast it recovers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StrokeBand {
    /// The actuators' end stops (m).
    pub min: f64,
    pub max: f64,
    /// Distance kept from each end stop (m): room for the tracking error.
    pub margin: f64,
    /// Largest rate at which the share returns toward 1 (1/s).
    pub recovery_rate: f64,
}

impl StrokeBand {
    /// The reference plant's stroke, a 3 mm margin, 5 s to recover fully.
    pub fn of_reference_plant() -> Self {
        Self {
            min: 0.14,
            max: 0.27,
            margin: 0.003,
            recovery_rate: 0.2,
        }
    }
}

/// Bisection steps for the feasible share (resolution 2^-30).
const BISECTION_STEPS: usize = 30;

/// Rotation vector of a unit quaternion (its logarithm, doubled).
fn rotation_vector(q: &Quat) -> nalgebra::Vector3<f64> {
    let v = nalgebra::Vector3::new(q[1], q[2], q[3]);
    let s = v.norm();
    if s < 1e-300 {
        return v * 2.0;
    }
    let w = q[0];
    // The shorter way round: q and -q are the same attitude.
    let angle = 2.0 * s.atan2(w.abs());
    let sign = if w < 0.0 { -1.0 } else { 1.0 };
    v * (sign * angle / s)
}

impl StrokeBand {
    /// Refuses a band with no room, naming the parameter.
    pub fn validate(&self) -> Result<(), ParamError> {
        let finite = [self.min, self.max, self.margin, self.recovery_rate]
            .iter()
            .all(|x| x.is_finite());
        if !finite || self.min <= 0.0 || self.max <= self.min {
            return fail(
                "stroke_max",
                format!(
                    "the stroke [{}, {}] m must be positive and nonempty",
                    self.min, self.max
                ),
            );
        }
        if self.margin < 0.0 || 2.0 * self.margin >= self.max - self.min {
            return fail(
                "stroke_margin",
                format!(
                    "a margin of {} m leaves no room in the stroke [{}, {}] m",
                    self.margin, self.min, self.max
                ),
            );
        }
        if self.recovery_rate <= 0.0 {
            return fail(
                "recovery_rate",
                format!("must be positive, got {}", self.recovery_rate),
            );
        }
        Ok(())
    }

    /// The stance that rides with the deck: the reference in the deck's frame.
    fn following(reference: &Pose, base: &Pose) -> Pose {
        Pose {
            p: base.p + rotation(&base.q) * reference.p,
            q: quat_mul(&base.q, &reference.q),
        }
    }

    /// The governed reference at share `s` on the deck `base`.
    pub fn reference(&self, reference: &Pose, base: &Pose, share: f64) -> Pose {
        if share >= 1.0 {
            return *reference;
        }
        let follow = Self::following(reference, base);
        let towards = quat_mul(&quat_conj(&follow.q), &reference.q);
        Pose {
            p: follow.p + (reference.p - follow.p) * share,
            q: quat_mul(
                &follow.q,
                &quat_from_rotation_vector(&(rotation_vector(&towards) * share)),
            ),
        }
    }

    fn reachable(&self, geometry: &Geometry, stance: &Pose, base: &Pose) -> bool {
        let (lo, hi) = (self.min + self.margin, self.max - self.margin);
        Legs::new(geometry, stance, base)
            .length
            .iter()
            .all(|l| (lo..=hi).contains(l))
    }

    /// The largest share whose stance keeps every leg in the band on `base`
    /// (0, riding with the deck, when none does).
    pub fn feasible_share(&self, geometry: &Geometry, reference: &Pose, base: &Pose) -> f64 {
        if self.reachable(geometry, reference, base) {
            return 1.0;
        }
        let (mut good, mut bad) = (0.0, 1.0);
        for _ in 0..BISECTION_STEPS {
            let mid = 0.5 * (good + bad);
            if self.reachable(geometry, &self.reference(reference, base, mid), base) {
                good = mid;
            } else {
                bad = mid;
            }
        }
        good
    }

    /// The share after a step of `h`: down at once to `target`, up at most
    /// at the recovery rate.
    pub fn next_share(&self, share: f64, target: f64, h: f64) -> f64 {
        if target <= share {
            target
        } else {
            target.min(share + self.recovery_rate * h)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;
    use stewart_core::math::{quat_from_euler, quat_identity};

    fn home() -> Pose {
        Pose {
            p: Vector3::new(0.0, 0.0, 0.18),
            q: quat_identity(),
        }
    }

    fn deck(z: f64, roll: f64) -> Pose {
        Pose {
            p: Vector3::new(0.0, 0.0, z),
            q: quat_from_euler(&Vector3::new(roll, 0.0, 0.0)),
        }
    }

    #[test]
    fn the_share_interpolates_from_riding_with_the_deck_to_the_reference() {
        let band = StrokeBand::of_reference_plant();
        let base = deck(0.03, 0.2);
        assert_eq!(band.reference(&home(), &base, 1.0), home());
        let ride = band.reference(&home(), &base, 0.0);
        let follow = StrokeBand::following(&home(), &base);
        assert!((ride.p - follow.p).norm() < 1e-15 && (ride.q - follow.q).norm() < 1e-15);
        // Halfway: half the roll, half the offset.
        let half = band.reference(&home(), &base, 0.5);
        let rpy = stewart_core::math::euler_from_quat(&half.q);
        assert!((rpy.x - 0.1).abs() < 1e-12, "{rpy:?}");
        assert!((half.p - (home().p + follow.p) * 0.5).norm() < 1e-15);
        // The legs at share 0 are the home lengths.
        let g = Geometry::table2();
        let at_home = Legs::new(&g, &home(), &deck(0.0, 0.0)).length;
        let riding = Legs::new(&g, &ride, &base).length;
        for (a, b) in at_home.iter().zip(riding) {
            assert!((a - b).abs() < 1e-12);
        }
    }

    #[test]
    fn the_feasible_share_keeps_every_leg_in_the_band_and_no_more_than_needed() {
        let band = StrokeBand::of_reference_plant();
        let g = Geometry::table2();
        // A small deck motion: the reference itself is reachable.
        assert_eq!(band.feasible_share(&g, &home(), &deck(0.005, 0.02)), 1.0);
        // A large one: some share in (0, 1), on the band's edge.
        let base = deck(0.06, 0.25);
        let s = band.feasible_share(&g, &home(), &base);
        assert!(s > 0.0 && s < 1.0, "{s}");
        let legs = Legs::new(&g, &band.reference(&home(), &base, s), &base).length;
        let (lo, hi) = (band.min + band.margin, band.max - band.margin);
        assert!(legs.iter().all(|l| (lo..=hi).contains(l)), "{legs:?}");
        let edge = legs
            .iter()
            .map(|l| (l - lo).min(hi - l))
            .fold(f64::INFINITY, f64::min);
        assert!(
            edge < 1e-6,
            "the share is the largest: a leg sits on the band's edge ({edge:e})"
        );
    }

    #[test]
    fn the_share_drops_at_once_and_recovers_at_its_rate() {
        let band = StrokeBand::of_reference_plant();
        assert_eq!(band.next_share(1.0, 0.3, 1e-3), 0.3);
        let up = band.next_share(0.3, 1.0, 1e-3);
        assert!((up - (0.3 + 0.2e-3)).abs() < 1e-15);
        assert_eq!(band.next_share(0.9999, 1.0, 1.0), 1.0);
    }

    #[test]
    fn a_band_without_room_is_refused_by_name() {
        let bad = StrokeBand {
            margin: 0.07,
            ..StrokeBand::of_reference_plant()
        };
        assert_eq!(bad.validate().unwrap_err().name, "stroke_margin");
        let bad = StrokeBand {
            recovery_rate: 0.0,
            ..StrokeBand::of_reference_plant()
        };
        assert_eq!(bad.validate().unwrap_err().name, "recovery_rate");
        assert!(StrokeBand::of_reference_plant().validate().is_ok());
    }
}
