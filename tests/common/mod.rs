//! What more than one integration test builds its scenarios from.

/// (5.4) through BaseMotion's preset 0 with every amplitude times `k`,
/// every phase 0 (the deck starts level: at 4 times (5.4)'s phases the
/// first stance is already beyond the stroke).
pub fn deck_times(k: f64) -> String {
    let p = [0.006, 0.003, 0.015].map(|a| a * k);
    let r = [
        0.13962634015954636,
        0.20943951023931953,
        0.017453292519943295,
    ]
    .map(|a| a * k);
    format!(
        "[deck]\npreset = 0\n\"amplitude_p[1]\" = {}\n\"amplitude_p[2]\" = {}\n\"amplitude_p[3]\" = {}\n\"amplitude_rpy[1]\" = {}\n\"amplitude_rpy[2]\" = {}\n\"amplitude_rpy[3]\" = {}\n{}",
        p[0],
        p[1],
        p[2],
        r[0],
        r[1],
        r[2],
        (1..=3)
            .map(|i| format!("\"phase_p[{i}]\" = 0.0\n\"phase_rpy[{i}]\" = 0.0\n"))
            .collect::<String>()
    )
}
