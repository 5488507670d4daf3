//! The platform's physics, plain Rust with no FMI and no solver in it:
//! quaternions and rotations ([`math`], chapter 2), the plant on its six legs
//! ([`physics`], chapter 3) and the deck motion that disturbs it ([`motion`],
//! section 5.3).

pub mod math;
pub mod motion;
pub mod params;
pub mod physics;
