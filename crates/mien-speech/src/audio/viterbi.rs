//! The cheapest sequence of classes over a run of frames, with a cost per change and a
//! minimum duration per class (each class a chain of `min_frames` states), by Viterbi.
//! Ties go to the lower class index, so the result is deterministic.

/// The cheapest path through `costs` (`costs[t][s]`: frame `t` in class `s`, each row
/// `classes` long): a change of class costs `switch_cost`, and a class lasts at least
/// `min_frames` frames unless the run starts or ends within it. Returns one class per frame.
pub(crate) fn best_path(
    costs: &[f64],
    classes: usize,
    switch_cost: f64,
    min_frames: usize,
) -> Vec<usize> {
    if classes == 0 || costs.len() < classes {
        return Vec::new();
    }
    let n = costs.len() / classes;
    let m = min_frames.max(1);
    let states = classes * m;
    // State `s * m + c`: class `s`, `c + 1` frames into it (the last, `m - 1`, is "at
    // least m"). Back pointers as state indices.
    let mut score = vec![f64::INFINITY; states];
    let mut next = vec![f64::INFINITY; states];
    let mut back = vec![0u32; n * states];
    // The run's first class is free of the minimum, as its last is.
    for s in 0..classes {
        score[s * m + m - 1] = costs[s];
    }
    for t in 1..n {
        // The best finished state (any class at chain end) to switch from, per class:
        // the best and second-best ends, so a class never "switches" from itself.
        let mut best = (f64::INFINITY, usize::MAX);
        let mut second = (f64::INFINITY, usize::MAX);
        for s in 0..classes {
            let v = score[s * m + m - 1];
            if v < best.0 {
                second = best;
                best = (v, s);
            } else if v < second.0 {
                second = (v, s);
            }
        }
        for s in 0..classes {
            let c_t = costs[t * classes + s];
            let row = t * states;
            // Entering class s from another class's chain end.
            let from = if best.1 == s { second } else { best };
            let (enter, enter_from) = (from.0 + switch_cost, from.1);
            if m == 1 {
                let stay = score[s];
                let (v, b) = if stay <= enter || enter_from == usize::MAX {
                    (stay, s)
                } else {
                    (enter, enter_from)
                };
                next[s] = v + c_t;
                back[row + s] = b as u32;
                continue;
            }
            next[s * m] = if enter_from == usize::MAX {
                f64::INFINITY
            } else {
                back[row + s * m] = (enter_from * m + m - 1) as u32;
                enter + c_t
            };
            for c in 1..m - 1 {
                next[s * m + c] = score[s * m + c - 1] + c_t;
                back[row + s * m + c] = (s * m + c - 1) as u32;
            }
            let (a, b) = (score[s * m + m - 2], score[s * m + m - 1]);
            let (v, from) = if b <= a {
                (b, s * m + m - 1)
            } else {
                (a, s * m + m - 2)
            };
            next[s * m + m - 1] = v + c_t;
            back[row + s * m + m - 1] = from as u32;
        }
        std::mem::swap(&mut score, &mut next);
    }
    let mut state = 0;
    for s in 1..states {
        if score[s] < score[state] {
            state = s;
        }
    }
    let mut path = vec![0usize; n];
    for t in (0..n).rev() {
        path[t] = state / m;
        if t > 0 {
            state = back[t * states + state] as usize;
        }
    }
    path
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn follows_clear_evidence_and_ignores_a_blip() {
        // Two classes; class 1 is cheaper for frames 5..10, and for the lone frame 2.
        let mut costs = Vec::new();
        for t in 0..15 {
            let one = (5..10).contains(&t) || t == 2;
            costs.extend_from_slice(if one { &[1.0, 0.0] } else { &[0.0, 1.0] });
        }
        let path = best_path(&costs, 2, 1.5, 1);
        let want: Vec<usize> = (0..15).map(|t| usize::from((5..10).contains(&t))).collect();
        assert_eq!(path, want);
        // With a minimum of 7 frames the 6-frame stretch of class 1 lasts a frame
        // longer, on the side where that costs less.
        let mut costs = Vec::new();
        for t in 0..15 {
            costs.extend_from_slice(match t {
                0..5 => &[0.0, 3.0],
                5..11 => &[1.0, 0.0],
                _ => &[0.0, 1.0],
            });
        }
        let want: Vec<usize> = (0..15).map(|t| usize::from((5..12).contains(&t))).collect();
        assert_eq!(best_path(&costs, 2, 0.0, 7), want);
    }

    #[test]
    fn degenerate_inputs() {
        assert!(best_path(&[], 3, 1.0, 2).is_empty());
        assert_eq!(best_path(&[0.5, 0.2], 2, 1.0, 4), vec![1]);
        assert_eq!(best_path(&[1.0, 1.0, 1.0], 3, 0.0, 0), vec![0]);
    }
}
