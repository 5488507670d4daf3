//! Stroke awareness: a reference governor that keeps the commanded stance
//! reachable. The controller holds the platform at its reference in the
//! world; when the deck moves further than the legs' stroke can
//! compensate, holding it there would drive legs into their end stops.
//! Instead the reference gives way, degree of freedom by degree of freedom,
//! toward the stance that rides with the deck (the home stance in the
//! deck's frame, legs at their home lengths):
//!
//! `r = r_follow + S (r_ref - r_follow)`, per degree of freedom: the
//! position's world x, y, z (surge, sway, heave of a ship on its mean
//! course) and the attitude's rotation vector from the following stance to
//! the reference, in the deck's frame (roll, pitch, yaw). Each share of `S`
//! is in [0, 1]; with all six equal this is one share of the whole way.
//!
//! The shares give way in ranks (`give_way_*`, lower first): the first rank
//! gives up as much as it must, down to riding with the deck, before the
//! next gives up any; degrees of freedom of one rank give way together. By
//! default yaw goes first, then surge and sway, and heave, roll and pitch
//! (what a gangway's tip needs) last. The shares kept are the largest, in
//! that order, whose stance has every leg within `[stroke_min + margin,
//! stroke_max - margin]` on the measured deck now and on the deck carried
//! on by its measured twist over the look-ahead: a leg closing on its stop
//! at speed is met before it arrives, with time for the top to follow.
//!
//! A share drops at once when the deck demands it (safety first) and
//! recovers at most at `recovery_rate` per second when the motion falls
//! back, so the platform returns to its reference without a step. Without
//! a reachability problem every share stays 1 and the reference is the
//! user's, bit for bit.

use nalgebra::Vector3;
use stewart_core::math::{quat_conj, quat_from_rotation_vector, quat_mul, rotation, Quat};
use stewart_core::params::{fail, ParamError};
use stewart_core::physics::geometry::Geometry;
use stewart_core::physics::kinematics::{Legs, Pose, Twist};

/// The degrees of freedom the governor gives way in, in the order of its
/// shares: surge, sway, heave (world x, y, z), roll, pitch, yaw (about the
/// deck's axes).
pub const DEGREES_OF_FREEDOM: [&str; 6] = ["surge", "sway", "heave", "roll", "pitch", "yaw"];

/// The share of each degree of freedom's compensation kept (1: all of
/// it, 0: riding with the deck), in the order of [`DEGREES_OF_FREEDOM`].
pub type Shares = [f64; 6];

/// Every degree of freedom held: the user's reference.
pub const HELD: Shares = [1.0; 6];

/// The band the governor keeps the legs in, how far ahead it looks, the
/// order it gives way in, and how fast it recovers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StrokeBand {
    /// The actuators' end stops (m).
    pub min: f64,
    pub max: f64,
    /// Distance kept from each end stop (m): room for the tracking error.
    pub margin: f64,
    /// Largest rate at which a share returns toward 1 (1/s).
    pub recovery_rate: f64,
    /// How far ahead (s) the deck is carried on by its twist when the
    /// stance is checked (0: the deck as measured only).
    pub lookahead: f64,
    /// Per degree of freedom ([`DEGREES_OF_FREEDOM`]), its rank in giving
    /// way: lower ranks give way first, equal ranks together.
    pub give_way_rank: [i32; 6],
}

impl StrokeBand {
    /// The reference plant's stroke, a 3 mm margin, 5 s to recover fully,
    /// 0.15 s of look-ahead; yaw gives way first, then surge and sway, then
    /// heave, roll and pitch.
    pub fn of_reference_plant() -> Self {
        Self {
            min: 0.14,
            max: 0.27,
            margin: 0.003,
            recovery_rate: 0.2,
            lookahead: 0.15,
            give_way_rank: [2, 2, 3, 3, 3, 1],
        }
    }
}

/// Bisection steps for a feasible share (resolution 2^-30).
const BISECTION_STEPS: usize = 30;

/// The decks checked over the look-ahead: now and at these shares of it.
const LOOKAHEAD_POINTS: [f64; 4] = [0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0];

/// Rotation vector of a unit quaternion (its logarithm, doubled).
fn rotation_vector(q: &Quat) -> Vector3<f64> {
    let v = Vector3::new(q[1], q[2], q[3]);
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

/// The deck at `base` carried on by its world-frame `twist` for `t`.
fn carried_on(base: &Pose, twist: &Twist, t: f64) -> Pose {
    Pose {
        p: base.p + twist.v * t,
        q: quat_mul(&quat_from_rotation_vector(&(twist.w * t)), &base.q),
    }
}

impl StrokeBand {
    /// Refuses a band with no room, naming the parameter.
    pub fn validate(&self) -> Result<(), ParamError> {
        let finite = [
            self.min,
            self.max,
            self.margin,
            self.recovery_rate,
            self.lookahead,
        ]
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
        if self.lookahead < 0.0 {
            return fail(
                "stroke_lookahead",
                format!("must not be negative, got {} s", self.lookahead),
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

    /// The governed reference with `shares` kept on the deck `base`.
    pub fn reference(&self, reference: &Pose, base: &Pose, shares: &Shares) -> Pose {
        if *shares == HELD {
            return *reference;
        }
        let follow = Self::following(reference, base);
        let towards = rotation_vector(&quat_mul(&quat_conj(&follow.q), &reference.q));
        let kept = |v: Vector3<f64>, first: usize| {
            Vector3::new(
                v.x * shares[first],
                v.y * shares[first + 1],
                v.z * shares[first + 2],
            )
        };
        Pose {
            p: follow.p + kept(reference.p - follow.p, 0),
            q: quat_mul(&follow.q, &quat_from_rotation_vector(&kept(towards, 3))),
        }
    }

    fn reachable_on(
        &self,
        geometry: &Geometry,
        reference: &Pose,
        base: &Pose,
        shares: &Shares,
    ) -> bool {
        let (lo, hi) = (self.min + self.margin, self.max - self.margin);
        let stance = self.reference(reference, base, shares);
        Legs::new(geometry, &stance, base)
            .length
            .iter()
            .all(|l| (lo..=hi).contains(l))
    }

    /// Whether the stance of `shares` keeps every leg in the band on the
    /// deck `base` and on the deck carried on by `twist` over the
    /// look-ahead.
    pub fn holds(
        &self,
        geometry: &Geometry,
        reference: &Pose,
        base: &Pose,
        twist: &Twist,
        shares: &Shares,
    ) -> bool {
        LOOKAHEAD_POINTS.iter().all(|k| {
            let deck = carried_on(base, twist, k * self.lookahead);
            self.reachable_on(geometry, reference, &deck, shares)
        })
    }

    /// The ranks in giving-way order, each with its degrees of freedom.
    fn ranks(&self) -> Vec<Vec<usize>> {
        let mut order: Vec<i32> = self.give_way_rank.to_vec();
        order.sort_unstable();
        order.dedup();
        order
            .into_iter()
            .map(|r| (0..6).filter(|&k| self.give_way_rank[k] == r).collect())
            .collect()
    }

    /// The shares to keep on `base` moving with `twist`: every one 1 when
    /// that holds; else rank by rank, lowest first, each rank's share the
    /// largest that holds with the ranks before it given up entirely (its
    /// share 0 when even that does not hold, the next rank then giving
    /// way). All 0, riding with the deck, when nothing else holds.
    pub fn feasible_shares(
        &self,
        geometry: &Geometry,
        reference: &Pose,
        base: &Pose,
        twist: &Twist,
    ) -> Shares {
        let holds = |s: &Shares| self.holds(geometry, reference, base, twist, s);
        let mut shares = HELD;
        if holds(&shares) {
            return shares;
        }
        for rank in self.ranks() {
            let with = |x: f64, s: &Shares| {
                let mut s = *s;
                rank.iter().for_each(|&k| s[k] = x);
                s
            };
            if !holds(&with(0.0, &shares)) {
                shares = with(0.0, &shares);
                continue;
            }
            let (mut good, mut bad) = (0.0, 1.0);
            for _ in 0..BISECTION_STEPS {
                let mid = 0.5 * (good + bad);
                if holds(&with(mid, &shares)) {
                    good = mid;
                } else {
                    bad = mid;
                }
            }
            return with(good, &shares);
        }
        shares
    }

    /// The shares after a step of `h`, each down at once to its `target`,
    /// up at most at the recovery rate, and in the order of giving way
    /// reversed: a rank recovers only once every rank that gives way after
    /// it is back at its target. The target itself where the shares so
    /// moved do not hold on `base` moving with `twist`.
    #[allow(clippy::too_many_arguments)]
    pub fn next_shares(
        &self,
        geometry: &Geometry,
        reference: &Pose,
        base: &Pose,
        twist: &Twist,
        shares: &Shares,
        target: &Shares,
        h: f64,
    ) -> Shares {
        let mut next = *shares;
        let mut later_recovered = true;
        for rank in self.ranks().iter().rev() {
            for &k in rank {
                next[k] = if later_recovered {
                    self.next_share(shares[k], target[k], h)
                } else {
                    shares[k].min(target[k])
                };
            }
            later_recovered &= rank.iter().all(|&k| next[k] >= target[k]);
        }
        if next == *target || self.holds(geometry, reference, base, twist, &next) {
            next
        } else {
            *target
        }
    }

    /// One share after a step of `h`: down at once to `target`, up at most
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
        assert_eq!(band.reference(&home(), &base, &HELD), home());
        let ride = band.reference(&home(), &base, &[0.0; 6]);
        let follow = StrokeBand::following(&home(), &base);
        assert!((ride.p - follow.p).norm() < 1e-15 && (ride.q - follow.q).norm() < 1e-15);
        // Halfway: half the roll, half the offset.
        let half = band.reference(&home(), &base, &[0.5; 6]);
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

    fn still() -> Twist {
        Twist {
            v: Vector3::zeros(),
            w: Vector3::zeros(),
        }
    }

    /// The smallest distance of a leg to the band's edges (negative:
    /// outside).
    fn room(band: &StrokeBand, g: &Geometry, stance: &Pose, base: &Pose) -> f64 {
        let (lo, hi) = (band.min + band.margin, band.max - band.margin);
        Legs::new(g, stance, base)
            .length
            .iter()
            .map(|l| (l - lo).min(hi - l))
            .fold(f64::INFINITY, f64::min)
    }

    #[test]
    fn the_feasible_share_keeps_every_leg_in_the_band_and_no_more_than_needed() {
        let band = StrokeBand {
            give_way_rank: [1; 6],
            ..StrokeBand::of_reference_plant()
        };
        let g = Geometry::table2();
        // A small deck motion: the reference itself is reachable.
        let small = band.feasible_shares(&g, &home(), &deck(0.005, 0.02), &still());
        assert_eq!(small, HELD);
        // A large one: one share in (0, 1), on the band's edge.
        let base = deck(0.06, 0.25);
        let s = band.feasible_shares(&g, &home(), &base, &still());
        assert!(
            s.iter().all(|x| *x == s[0]) && s[0] > 0.0 && s[0] < 1.0,
            "{s:?}"
        );
        let edge = room(&band, &g, &band.reference(&home(), &base, &s), &base);
        assert!(
            (0.0..1e-6).contains(&edge),
            "the share is the largest: a leg sits on the band's edge ({edge:e})"
        );
    }

    #[test]
    fn the_ranks_give_way_in_order_each_as_far_as_riding_with_the_deck() {
        let band = StrokeBand::of_reference_plant();
        let g = Geometry::table2();
        // Heave and roll beyond the stroke, with a yaw and a sway: yaw
        // and then surge and sway give way entirely before heave, roll
        // and pitch give any.
        let base = Pose {
            p: Vector3::new(0.0, 0.03, 0.06),
            q: quat_from_euler(&Vector3::new(0.25, 0.0, 0.1)),
        };
        let s = band.feasible_shares(&g, &home(), &base, &still());
        assert_eq!((s[5], s[0], s[1]), (0.0, 0.0, 0.0), "{s:?}");
        assert!(
            s[2] > 0.0 && s[2] < 1.0 && s[2] == s[3] && s[3] == s[4],
            "{s:?}"
        );
        let edge = room(&band, &g, &band.reference(&home(), &base, &s), &base);
        assert!((0.0..1e-6).contains(&edge), "{edge:e}");
        // A yaw alone beyond the stroke: only yaw gives way.
        let twisted = Pose {
            p: Vector3::zeros(),
            q: quat_from_euler(&Vector3::new(0.0, 0.0, 1.0)),
        };
        let s = band.feasible_shares(&g, &home(), &twisted, &still());
        assert!(s[5] > 0.0 && s[5] < 1.0 && s[..5] == [1.0; 5], "{s:?}");
    }

    #[test]
    fn the_look_ahead_gives_way_before_a_fast_deck_arrives() {
        let band = StrokeBand::of_reference_plant();
        let g = Geometry::table2();
        // Reachable as it is, not 0.1 s on at 0.3 m/s of heave.
        let base = deck(0.055, 0.0);
        assert_eq!(band.feasible_shares(&g, &home(), &base, &still()), HELD);
        let rising = Twist {
            v: Vector3::new(0.0, 0.0, 0.3),
            w: Vector3::zeros(),
        };
        let s = band.feasible_shares(&g, &home(), &base, &rising);
        assert!(s[2] < 1.0, "{s:?}");
        let ahead = carried_on(&base, &rising, band.lookahead);
        assert!(room(&band, &g, &band.reference(&home(), &ahead, &s), &ahead) >= 0.0);
    }

    #[test]
    fn the_ranks_recover_in_reverse_order() {
        let band = StrokeBand::of_reference_plant();
        let g = Geometry::table2();
        let (base, h) = (deck(0.0, 0.0), 1e-3);
        let given: Shares = [0.0, 0.0, 0.5, 0.5, 0.5, 0.0];
        let next = band.next_shares(&g, &home(), &base, &still(), &given, &HELD, h);
        let up = 0.5 + band.recovery_rate * h;
        assert_eq!(next, [0.0, 0.0, up, up, up, 0.0]);
        let next = band.next_shares(
            &g,
            &home(),
            &base,
            &still(),
            &[0.0, 0.0, 1.0, 1.0, 1.0, 0.0],
            &HELD,
            h,
        );
        let up = band.recovery_rate * h;
        assert_eq!(next, [up, up, 1.0, 1.0, 1.0, 0.0]);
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
        let bad = StrokeBand {
            lookahead: -0.1,
            ..StrokeBand::of_reference_plant()
        };
        assert_eq!(bad.validate().unwrap_err().name, "stroke_lookahead");
        assert!(StrokeBand::of_reference_plant().validate().is_ok());
    }
}
