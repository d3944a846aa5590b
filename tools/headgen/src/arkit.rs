//! The 52 ARKit blend-shape names, in Apple's order (as Live Link Face streams them).

use std::sync::LazyLock;

/// Every target name, from `assets/rigs/arkit52_shapes.txt` (the list mien's weight
/// exports read); each `…Right` name comes after its `…Left` twin.
pub static NAMES: LazyLock<Vec<&str>> = LazyLock::new(|| {
    include_str!("../../../assets/rigs/arkit52_shapes.txt")
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .collect()
});
