//! The base under a model that would tip as it stands (`stability.base`):
//! a plinth over the rectangle that holds its feet and, with a margin, the
//! point below its centre of mass, so the lever rule holds on the table.
//! The bricks above it then hold or not by their knobs, as the stability
//! stage weighs them.

use super::stance::{MARGIN, Stance};
use crate::config::{Base, Settings, Support};
use crate::voxel::{Plinth, Preprocessed};
use glam::{DVec2, UVec2};

/// The plinth `settings` ask for under `pre`, or `None`.
pub(crate) fn plinth_for(settings: &Settings, pre: &Preprocessed) -> Option<Plinth> {
    let config = &settings.config.stability;
    let layer = settings.config.grid.voxel_aspect.height_ratio();
    let stance = Stance::of(&pre.hollow, layer);
    let wanted = match config.base {
        Base::None => false,
        Base::Plinth => true,
        Base::Auto => config.support == Support::Table && !stance.stands(),
    };
    wanted.then(|| rectangle(pre, stance.centre))
}

/// The smallest rectangle of columns of the grid that holds the feet on
/// layer 0 and the centre with a stud and the margin around it, at least
/// two studs each way.
fn rectangle(pre: &Preprocessed, centre: DVec2) -> Plinth {
    let dims = pre.hollow.dims();
    let columns = DVec2::new(dims.x as f64, dims.z as f64);
    let reach = 1.0 + MARGIN;
    let mut lo = (centre - reach).max(DVec2::ZERO);
    let mut hi = (centre + reach).min(columns);
    for c in pre.hollow.occupied().take_while(|c| c.y == 0) {
        let (x, z) = (c.x as f64, c.z as f64);
        lo = lo.min(DVec2::new(x, z));
        hi = hi.max(DVec2::new(x + 1.0, z + 1.0));
    }
    let (mut min, mut max) = (lo.floor().as_uvec2(), hi.ceil().as_uvec2());
    let limit = UVec2::new(dims.x, dims.z);
    for axis in 0..2 {
        while max[axis] - min[axis] < 2 && (min[axis] > 0 || max[axis] < limit[axis]) {
            if max[axis] < limit[axis] {
                max[axis] += 1;
            } else {
                min[axis] -= 1;
            }
        }
    }
    Plinth { min, max }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::{PreprocessConfig, ShellThickness};
    use crate::voxel::{VoxelGrid, preprocess};
    use glam::UVec3;

    #[test]
    fn the_rectangle_holds_the_feet_and_the_centre_with_a_margin() {
        // A 1x1 foot at (6, 0, 2) under a bar along x from 0 to 7 at
        // layer 1: the centre is far left of the foot.
        let dims = UVec3::new(8, 2, 5);
        let bar = (0..8).map(|x| UVec3::new(x, 1, 2));
        let grid = VoxelGrid::from_cells(dims, bar.chain([UVec3::new(6, 0, 2)]));
        let config = PreprocessConfig {
            isolated: Default::default(),
            remove_isolated: None,
            hollow: false,
            shell: ShellThickness {
                neg_x: 1,
                pos_x: 1,
                bottom: 1,
                top: 1,
                neg_z: 1,
                pos_z: 1,
            },
        };
        let pre = preprocess(&grid, &config);
        let stance = Stance::of(&pre.hollow, 1.2);
        // Centre x = (8 · 4 + 6.5) / 9, z = 2.5.
        assert!((stance.centre.x - 38.5 / 9.0).abs() < 1e-12);
        assert!(!stance.stands());
        let plinth = rectangle(&pre, stance.centre);
        // x from floor(4.28 − 1.25) = 3 to the foot's 7; z from
        // floor(2.5 − 1.25) = 1 to ceil(3.75) = 4.
        assert_eq!(
            plinth,
            Plinth {
                min: UVec2::new(3, 1),
                max: UVec2::new(7, 4)
            }
        );
    }
}
