//! The base under a model that would tip as it stands (`stability.base`):
//! a plinth over the rectangle that holds its feet and, with a margin, the
//! point below its centre of mass, so the lever rule holds on the table,
//! with a post up to each foot that ends a little above the table (a
//! horse's hind legs shorter than its front ones): otherwise the whole
//! weight hangs on the feet that reach it, and their knobs tear. The
//! bricks then hold or not by their knobs, as the stability stage weighs
//! them.

use super::stance::{MARGIN, Stance};
use crate::config::{Base, Settings, Support};
use crate::voxel::{PLINTH_BRICKS, Plinth, Preprocessed, VoxelGrid};
use glam::{DVec2, UVec2};

/// The plinth `settings` ask for under `pre`, or `None`.
pub(crate) fn plinth_for(settings: &Settings, pre: &Preprocessed) -> Option<Plinth> {
    let config = &settings.config.stability;
    let layer = settings.config.grid.layer_height();
    let stance = Stance::of(&pre.hollow, layer);
    let wanted = match config.base {
        Base::None => false,
        Base::Plinth => true,
        Base::Auto => config.support == Support::Table && !stance.stands(),
    };
    let layers = PLINTH_BRICKS * 3 / settings.config.grid.vertical.plates_per_layer();
    wanted.then(|| rectangle(pre, stance.centre, posts(&pre.clean), layers))
}

/// How high a foot may end above the table, as a share of the model's
/// height, and still get a post: a leg, not a raised arm or a tail.
const POST_REACH: f64 = 1.0 / 3.0;

/// The columns under feet that end above the table: each region of
/// columns whose lowest voxel is at the same layer, from 1 to
/// `POST_REACH` of the height, with no column beside it reaching lower.
fn posts(clean: &VoxelGrid) -> Vec<(UVec2, u32)> {
    let d = clean.dims();
    let at = |x: u32, z: u32| (z * d.x + x) as usize;
    let mut bottom = vec![u32::MAX; (d.x * d.z) as usize];
    for c in clean.occupied() {
        let b = &mut bottom[at(c.x, c.z)];
        *b = (*b).min(c.y);
    }
    let reach = (d.y as f64 * POST_REACH).floor() as u32;
    let mut seen = vec![false; bottom.len()];
    let mut posts = Vec::new();
    for z in 0..d.z {
        for x in 0..d.x {
            let b = bottom[at(x, z)];
            if seen[at(x, z)] || b == 0 || b > reach {
                continue;
            }
            // The region of equal bottom, and whether anything beside it
            // reaches lower.
            let mut region = vec![UVec2::new(x, z)];
            seen[at(x, z)] = true;
            let mut lowest = true;
            let mut i = 0;
            while i < region.len() {
                let c = region[i].as_ivec2();
                i += 1;
                for n in [
                    c + glam::IVec2::X,
                    c - glam::IVec2::X,
                    c + glam::IVec2::Y,
                    c - glam::IVec2::Y,
                ] {
                    if n.x < 0 || n.y < 0 || n.x >= d.x as i32 || n.y >= d.z as i32 {
                        continue;
                    }
                    let (nx, nz) = (n.x as u32, n.y as u32);
                    let nb = bottom[at(nx, nz)];
                    if nb < b {
                        lowest = false;
                    } else if nb == b && !seen[at(nx, nz)] {
                        seen[at(nx, nz)] = true;
                        region.push(UVec2::new(nx, nz));
                    }
                }
            }
            if lowest {
                posts.extend(region.into_iter().map(|c| (c, b)));
            }
        }
    }
    posts
}

/// The smallest rectangle of columns of the grid that holds the feet on
/// layer 0, the posts and the centre with a stud and the margin around
/// it, at least two studs each way.
fn rectangle(pre: &Preprocessed, centre: DVec2, posts: Vec<(UVec2, u32)>, layers: u32) -> Plinth {
    let dims = pre.hollow.dims();
    let columns = DVec2::new(dims.x as f64, dims.z as f64);
    let reach = 1.0 + MARGIN;
    let mut lo = (centre - reach).max(DVec2::ZERO);
    let mut hi = (centre + reach).min(columns);
    let feet = pre
        .hollow
        .occupied()
        .take_while(|c| c.y == 0)
        .map(|c| UVec2::new(c.x, c.z));
    for c in feet.chain(posts.iter().map(|p| p.0)) {
        let (x, z) = (c.x as f64, c.y as f64);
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
    Plinth {
        min,
        max,
        posts,
        layers,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Settings;
    use crate::voxel::preprocess;
    use glam::UVec3;

    #[test]
    fn the_rectangle_holds_the_feet_and_the_centre_with_a_margin() {
        // A 1x1 foot at (6, 0, 2) under a bar along x from 0 to 7 at
        // layer 1: the centre is far left of the foot.
        let dims = UVec3::new(8, 2, 5);
        let bar = (0..8).map(|x| UVec3::new(x, 1, 2));
        let grid = VoxelGrid::from_cells(dims, bar.chain([UVec3::new(6, 0, 2)]));
        let mut config = Settings::embedded_default().config.preprocess;
        config.hollow = false;
        let pre = preprocess(&grid, &config);
        let stance = Stance::of(&pre.hollow, 1.2);
        // Centre x = (8 · 4 + 6.5) / 9, z = 2.5.
        assert!((stance.centre.x - 38.5 / 9.0).abs() < 1e-12);
        assert!(!stance.stands());
        assert!(
            posts(&pre.clean).is_empty(),
            "the bar is higher than its foot"
        );
        let plinth = rectangle(&pre, stance.centre, Vec::new(), 2);
        // x from floor(4.28 − 1.25) = 3 to the foot's 7; z from
        // floor(2.5 − 1.25) = 1 to ceil(3.75) = 4.
        assert_eq!(
            plinth,
            Plinth {
                min: UVec2::new(3, 1),
                max: UVec2::new(7, 4),
                posts: Vec::new(),
                layers: 2,
            }
        );
    }

    #[test]
    fn a_short_leg_gets_a_post_and_one_out_of_reach_none() {
        // A body at layers 5–11 over x 0..8, z 0; a front leg at x 7 down
        // to the table and a hind leg at x 0 down to layer 3, within the
        // reach of 12 / 3 = 4 layers. The body's underside, at 5, is
        // neither within reach nor lower than the legs beside it.
        let dims = UVec3::new(8, 12, 1);
        let body = (5..12).flat_map(|y| (0..8).map(move |x| UVec3::new(x, y, 0)));
        let front = (0..5).map(|y| UVec3::new(7, y, 0));
        let hind = (3..5).map(|y| UVec3::new(0, y, 0));
        let grid = VoxelGrid::from_cells(dims, body.chain(front).chain(hind));
        assert_eq!(posts(&grid), vec![(UVec2::new(0, 0), 3)]);
        // A leg ending at layer 5 of 12 is past the reach of 4.
        let high = VoxelGrid::from_cells(
            dims,
            (6..12)
                .flat_map(|y| (0..8).map(move |x| UVec3::new(x, y, 0)))
                .chain((0..6).map(|y| UVec3::new(7, y, 0)))
                .chain([UVec3::new(0, 5, 0)]),
        );
        assert!(posts(&high).is_empty());
    }
}
