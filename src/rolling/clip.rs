//! The patch in motion (issue 16): one tread block's passage through the
//! contact patch, as frames of consecutive time steps.
//!
//! The force maps of [`super::RunHistories`] are spread over the whole
//! measured window, a revolution: between two of them the tread moves
//! further than the patch is long, so no block can be followed and the
//! road cannot be seen to scroll. The clip instead starts at the step the
//! block's first element enters the leading row and ends when its last
//! element has left the trailing row, at a stride of whole steps chosen so
//! that the passage fits the frames asked for. At stride 1 the road and the
//! tread move n_t rows a frame, as they do a step (docs/dump.md).
//!
//! Nothing here is new physics: each frame copies the stepper's state at
//! that step (force per node, tip x1, belt x2, the road's top).

use serde::{Deserialize, Serialize};

use super::road::Road;
use super::stepper::Stepper;
use crate::tyre::TyreModel;

/// Upper limit on the frames of a clip (the page asks 96).
pub const MAX_CLIP_FRAMES: usize = 400;

/// Frames of one tread block's passage through the patch.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct PatchClip {
    /// Steps between frames (1: every step).
    pub stride_steps: usize,
    /// The tread column the block and the centre line are in (the column
    /// that carries most of the smooth-road load; `histories.history_node`'s).
    pub column: usize,
    /// Index of each frame's step in the measured window (0: its first
    /// step), as in `--dump`'s per-step histories, and its time, s.
    pub window_step: Vec<usize>,
    pub time_s: Vec<f64>,
    /// Contact force per node, N (rows × columns, row-major, row 0 the
    /// leading edge).
    pub force_maps_n: Vec<Vec<f64>>,
    /// Along the block's column, row by row from the leading edge: the
    /// road's top under each node (deformed, on a flexible road), the tread
    /// tip x1, and the belt carried to the tip, s + x2 (the tip without its
    /// tread compression c = x1 − s − x2), m.
    pub centre_road_m: Vec<Vec<f64>>,
    pub centre_tip_m: Vec<Vec<f64>>,
    pub centre_belt_m: Vec<Vec<f64>>,
    /// The rows the block's elements are in at each frame, [first, last]
    /// (first: nearest the leading edge). They run outside 0..rows while
    /// the block enters and leaves.
    pub block_rows: Vec<[i64; 2]>,
    /// The block's contact force at each frame (the sum over its elements
    /// inside the patch), N.
    pub block_force_n: Vec<f64>,
}

/// Which steps of a window the clip takes, from the block's first element.
pub(super) struct ClipPlan {
    first_step: i64,
    stride: i64,
    /// The last frame's step after the first.
    last: i64,
    block_first_m: i64,
    block_len: i64,
    column: usize,
}

impl ClipPlan {
    /// The passage of the block whose first element is `block_m`, of
    /// `block_len` elements, through `rows` rows moving `nt` rows a step,
    /// in at most `frames` frames; none when no frames are asked.
    pub(super) fn new(
        block_m: i64,
        block_len: i64,
        rows: usize,
        nt: i64,
        frames: usize,
        column: usize,
    ) -> Option<ClipPlan> {
        if frames == 0 {
            return None;
        }
        // Element m is at row step·n_t − m (Stepper::material_index): the
        // first enters row 0 at step ⌈m/n_t⌉, the last leaves row rows − 1
        // after step (m + len − 1 + rows − 1)/n_t.
        let first_step = (block_m + nt - 1).div_euclid(nt);
        let last_step = (block_m + block_len - 1 + rows as i64 - 1).div_euclid(nt);
        let passage = (last_step - first_step + 1).max(1);
        // Frames at 0, stride, 2·stride, … of the passage and at its last
        // step, so that the clip shows the block leave: with
        // stride = ⌈(passage − 1)/(frames − 1)⌉ they are at most `frames`.
        let stride = if frames == 1 {
            passage
        } else {
            ((passage - 1 + frames as i64 - 2) / (frames as i64 - 1)).max(1)
        };
        Some(ClipPlan {
            first_step,
            stride,
            last: if frames == 1 { 0 } else { passage - 1 },
            block_first_m: block_m,
            block_len,
            column,
        })
    }

    fn takes(&self, step: i64) -> bool {
        let j = step - self.first_step;
        (0..=self.last).contains(&j) && (j % self.stride == 0 || j == self.last)
    }

    /// Adds a frame when the stepper's current step is one of the clip's.
    pub(super) fn record(&self, clip: &mut PatchClip, st: &Stepper, road: &Road, tyre: &TyreModel, window_step: usize) {
        if !self.takes(st.step) {
            return;
        }
        let (rows, cols) = (tyre.grid.rows(), tyre.grid.columns());
        let nt = tyre.spec.grid.nt as i64;
        clip.stride_steps = self.stride as usize;
        clip.column = self.column;
        clip.window_step.push(window_step);
        clip.time_s.push(st.step as f64 * tyre.dt_s);
        clip.force_maps_n.push(st.force_n.clone());
        let centre: Vec<usize> = (0..rows).map(|r| r * cols + self.column).collect();
        clip.centre_road_m.push(
            centre
                .iter()
                .map(|&i| {
                    let element = road.element(st.material_index(i / cols, st.step));
                    st.offset_m + road.top(element, i % cols) - st.road_deflection_m(i)
                })
                .collect(),
        );
        clip.centre_tip_m.push(centre.iter().map(|&i| st.tip_m[i]).collect());
        let undeformed = &tyre.undeformed_height_m;
        clip.centre_belt_m
            .push(centre.iter().map(|&i| undeformed[i] + st.belt_m[i]).collect());
        let last_m = self.block_first_m + self.block_len - 1;
        let row_of = |m: i64| st.step * nt - m;
        clip.block_rows.push([row_of(last_m), row_of(self.block_first_m)]);
        clip.block_force_n.push(
            (self.block_first_m..=last_m)
                .map(row_of)
                .filter(|&r| (0..rows as i64).contains(&r))
                .map(|r| st.force_n[r as usize * cols + self.column])
                .sum(),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn steps(plan: &ClipPlan) -> Vec<i64> {
        (0..1000).filter(|&s| plan.takes(s)).collect()
    }

    #[test]
    fn a_passage_that_fits_is_every_step_from_entry_to_exit() {
        // Element 10 enters row 0 at step 10; element 13 leaves row 86 after step 99.
        let plan = ClipPlan::new(10, 4, 87, 1, 96, 3).unwrap();
        assert_eq!(plan.stride, 1);
        assert_eq!(steps(&plan), (10..=99).collect::<Vec<_>>());
    }

    #[test]
    fn a_longer_passage_is_strided_to_the_frames_asked_and_ends_at_the_exit() {
        // 90 steps in at most 30 frames: stride ⌈89/29⌉ = 4, then the exit.
        let plan = ClipPlan::new(10, 4, 87, 1, 30, 0).unwrap();
        assert_eq!(plan.stride, 4);
        let s = steps(&plan);
        assert!(s.len() <= 30);
        assert_eq!(s.len(), 24);
        assert_eq!((s[0], s[1], s[22], s[23]), (10, 14, 98, 99));
        // 88 steps in 30 frames: stride ⌈87/29⌉ = 3, frames 0, 3, …, 87: 30 of them.
        let exact = ClipPlan::new(10, 2, 87, 1, 30, 0).unwrap();
        let s = steps(&exact);
        assert_eq!((s.len(), exact.stride, *s.last().unwrap()), (30, 3, 97));
        let one = ClipPlan::new(10, 4, 87, 1, 1, 0).unwrap();
        assert_eq!(steps(&one), vec![10]);
    }

    #[test]
    fn two_rows_a_step_halve_the_passage() {
        // n_t = 2: element 11 is at row 2·6 − 11 = 1 at step 6, its first.
        let plan = ClipPlan::new(11, 4, 87, 2, 96, 0).unwrap();
        let s = steps(&plan);
        assert_eq!(s[0], 6);
        assert_eq!(*s.last().unwrap(), (11 + 3 + 86) / 2);
        assert!(ClipPlan::new(11, 4, 87, 2, 0, 0).is_none());
    }
}
