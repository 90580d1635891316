//! A base under a model that would tip: two bricks' height of voxels
//! under a rectangle of its footprint (two layers, or six plate layers),
//! laid before the automaton so that it is tiled, joined and weighed like
//! the rest. Two bricks, because one layer of bricks side by side is no
//! piece: the upper layer's bricks tie the lower's together across their
//! seams; and whole bricks' heights, so that the model on it keeps its
//! layers' places among the plates.

use super::grid::VoxelGrid;
use super::stages::{Preprocessed, Voxelized};
use glam::{UVec2, UVec3};

/// Brick heights of the base.
pub const PLINTH_BRICKS: u32 = 2;

/// A base laid under the model: layers `0..layers` over the
/// rectangle `min..max` (x, z; `max` exclusive), with the model on top,
/// and posts from it up to feet that end above the table.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Plinth {
    /// The rectangle's lowest corner (x, z).
    pub min: UVec2,
    /// Past its highest corner (x, z).
    pub max: UVec2,
    /// Columns (x, z) under a foot that hangs above the table, each with
    /// the model's layer its foot starts at: the post fills the layers
    /// below it.
    pub posts: Vec<(UVec2, u32)>,
    /// Its slab's voxel layers: `PLINTH_BRICKS` brick heights.
    pub layers: u32,
}

impl Plinth {
    /// Its size in studs (x, z).
    pub fn size(&self) -> UVec2 {
        self.max - self.min
    }

    /// Whether the voxel `cell` (of the raised grid) is part of it.
    pub fn contains(&self, cell: UVec3) -> bool {
        let column = UVec2::new(cell.x, cell.z);
        (cell.y < self.layers
            && (self.min.x..self.max.x).contains(&cell.x)
            && (self.min.y..self.max.y).contains(&cell.z))
            || self
                .posts
                .iter()
                .any(|&(c, foot)| c == column && cell.y < self.layers + foot)
    }

    /// Its voxels, in the raised grid.
    pub fn cells(&self) -> impl Iterator<Item = UVec3> + '_ {
        let slab = (0..self.layers).flat_map(move |y| {
            (self.min.y..self.max.y)
                .flat_map(move |z| (self.min.x..self.max.x).map(move |x| UVec3::new(x, y, z)))
        });
        let posts = self.posts.iter().flat_map(|&(c, foot)| {
            (self.layers..self.layers + foot).map(move |y| UVec3::new(c.x, y, c.y))
        });
        slab.chain(posts)
    }
}

/// Raises the model the plinth's layers, grids and placement alike,
/// and fills `plinth` below it in the solid, clean and hollow grids. The
/// rectangle must lie within the grid's columns.
pub fn lay_plinth(voxelized: &mut Voxelized, pre: &mut Preprocessed, plinth: Plinth) {
    let v = voxelized;
    let layers = plinth.layers;
    let raise = |grid: &mut VoxelGrid| *grid = grid.raised(layers);
    for grid in [&mut v.raw, &mut v.solid, &mut pre.clean, &mut pre.hollow]
        .into_iter()
        .chain(v.ray.as_mut())
        .chain(v.box_shell.as_mut())
        .chain(v.solid_box.as_mut())
    {
        raise(grid);
    }
    v.spec.dims.y += layers;
    v.spec.origin.y -= layers as f64 * v.spec.voxel_size.y;
    for cell in plinth.cells() {
        for grid in [&mut v.solid, &mut pre.clean, &mut pre.hollow] {
            grid.set(cell, true);
        }
    }
    pre.plinth = Some(plinth);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Settings;
    use crate::voxel::{GridSpec, preprocess, repair_voxel_input};

    #[test]
    fn a_plinth_lifts_the_model_and_fills_its_rectangle_below() {
        // A 1x1 column three voxels high at (1, 1) in a 3x3 footprint.
        let dims = UVec3::new(3, 3, 3);
        let column = VoxelGrid::from_cells(dims, (0..3).map(|y| UVec3::new(1, y, 1)));
        let mut v = repair_voxel_input(GridSpec::unit(dims), column);
        let mut config = Settings::embedded_default().config.preprocess;
        config.hollow = false;
        let mut pre = preprocess(&v.solid, &config);
        let plinth = Plinth {
            min: UVec2::new(0, 1),
            max: UVec2::new(3, 3),
            posts: Vec::new(),
            layers: 2,
        };
        lay_plinth(&mut v, &mut pre, plinth.clone());
        assert_eq!(v.spec.dims, UVec3::new(3, 5, 3));
        assert_eq!(v.spec.origin.y, -2.0);
        // 3 × 2 cells in each of two layers, and the column on top.
        assert_eq!(pre.hollow.count(), 12 + 3);
        assert_eq!(plinth.cells().count(), 12);
        assert!(pre.clean.get(UVec3::new(1, 4, 1)) && !pre.clean.get(UVec3::new(1, 1, 0)));
        assert!(plinth.contains(UVec3::new(2, 1, 2)) && !plinth.contains(UVec3::new(2, 2, 2)));
        assert_eq!(v.raw.count(), 3, "the voxelizer's own result gets no base");
    }
}
