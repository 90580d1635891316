//! The dense voxel grid and its placement in model space.

use crate::cell_index;
use crate::config::{Vertical, VoxelAspect};
use glam::{DVec3, IVec3, UVec3};
use serde::Serialize;

/// Where a grid sits in model space: voxel (i, j, k) spans
/// `origin + (i, j, k) * voxel_size` to `origin + (i+1, j+1, k+1) * voxel_size`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct GridSpec {
    /// Voxels along x, y, z.
    pub dims: UVec3,
    /// The model-space point of the grid's lowest corner.
    pub origin: DVec3,
    /// A voxel's size in model space.
    pub voxel_size: DVec3,
}

/// Why a grid could not be placed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GridError {
    /// The grid has more cells than the budget allows.
    #[error(
        "a {nx}x{ny}x{nz} grid has {cells} cells, over the budget of {budget} (a run would take about {mib} MiB)\n  fix: lower --resolution or raise grid.max_cells in the config"
    )]
    TooLarge {
        /// Cells along x.
        nx: u64,
        /// Cells along y.
        ny: u64,
        /// Cells along z.
        nz: u64,
        /// Cells in all.
        cells: u64,
        /// The most cells allowed (`grid.max_cells`).
        budget: u64,
        /// The memory a run would take, in MiB.
        mib: u64,
    },
    /// A run would take more memory than the machine has free.
    #[error(
        "a {nx}x{ny}x{nz} grid would take about {mib} MiB, but only {free_mib} MiB are free\n  fix: lower --resolution"
    )]
    OutOfMemory {
        /// Cells along x.
        nx: u64,
        /// Cells along y.
        ny: u64,
        /// Cells along z.
        nz: u64,
        /// The memory a run would take, in MiB.
        mib: u64,
        /// The memory free, in MiB.
        free_mib: u64,
    },
    /// The model has no extent: all its vertices coincide.
    #[error("the model has no extent (all its vertices coincide)\n  fix: check the input file")]
    NoExtent,
}

impl GridSpec {
    /// Fits a grid around `lo..hi` with `resolution` voxels along the longest
    /// axis (counted in studs and brick layers, so a model is as large in
    /// plates as in bricks), centred on the model; `vertical` cuts each
    /// brick layer into plate layers.
    pub fn fit(
        lo: DVec3,
        hi: DVec3,
        resolution: u32,
        aspect: VoxelAspect,
        vertical: Vertical,
        max_cells: u64,
    ) -> Result<Self, GridError> {
        let extent = hi - lo;
        let ratio = aspect.height_ratio();
        let longest = extent.x.max(extent.y / ratio).max(extent.z);
        if longest.is_nan() || longest <= 0.0 || !longest.is_finite() {
            return Err(GridError::NoExtent);
        }
        let width = longest / resolution as f64;
        let layer = ratio * vertical.plates_per_layer() as f64 / 3.0;
        let voxel_size = DVec3::new(width, width * layer, width);
        // Tolerate rounding so an extent of exactly n voxels gives n, not n+1.
        let count = |e: f64, s: f64| ((e / s) - 1e-9).ceil().max(1.0) as u64;
        let (nx, ny, nz) = (
            count(extent.x, voxel_size.x),
            count(extent.y, voxel_size.y),
            count(extent.z, voxel_size.z),
        );
        super::budget::check_cells([nx, ny, nz], max_cells)?;
        let dims = UVec3::new(nx as u32, ny as u32, nz as u32);
        let origin = (lo + hi) * 0.5 - dims.as_dvec3() * voxel_size * 0.5;
        Ok(Self {
            dims,
            origin,
            voxel_size,
        })
    }

    /// A grid of unit voxels at the origin, for voxel input.
    pub fn unit(dims: UVec3) -> Self {
        Self {
            dims,
            origin: DVec3::ZERO,
            voxel_size: DVec3::ONE,
        }
    }

    /// Model-space point in grid units (voxel (i, j, k) spans i..i+1, ...).
    pub fn to_grid(&self, p: DVec3) -> DVec3 {
        (p - self.origin) / self.voxel_size
    }
}

/// A dense occupancy grid, layer-major (y slowest) so that one layer of the
/// automaton is one contiguous slice.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct VoxelGrid {
    dims: UVec3,
    cells: Vec<bool>,
}

impl VoxelGrid {
    /// An empty grid of `dims` voxels.
    pub fn new(dims: UVec3) -> Self {
        Self {
            dims,
            cells: vec![false; (dims.x as usize) * (dims.y as usize) * (dims.z as usize)],
        }
    }

    /// A grid of `dims` voxels with `cells` occupied.
    pub fn from_cells(dims: UVec3, cells: impl IntoIterator<Item = UVec3>) -> Self {
        let mut grid = Self::new(dims);
        for c in cells {
            grid.set(c, true);
        }
        grid
    }

    /// Voxels along x, y, z.
    pub fn dims(&self) -> UVec3 {
        self.dims
    }

    /// Cells in all, occupied or not.
    pub fn len(&self) -> usize {
        self.cells.len()
    }

    /// Whether the grid has no cell.
    pub fn is_empty(&self) -> bool {
        self.cells.is_empty()
    }

    /// The index of cell `c` in memory order.
    #[inline]
    pub fn index(&self, c: UVec3) -> usize {
        cell_index::index_of(self.dims, c)
    }

    /// The cell at memory index `index`.
    #[inline]
    pub fn coord(&self, index: usize) -> UVec3 {
        cell_index::voxel_at(self.dims, index)
    }

    /// Whether `c` lies inside the grid.
    #[inline]
    pub fn contains(&self, c: IVec3) -> bool {
        c.cmpge(IVec3::ZERO).all() && c.cmplt(self.dims.as_ivec3()).all()
    }

    /// Whether cell `c` is occupied.
    #[inline]
    pub fn get(&self, c: UVec3) -> bool {
        self.cells[self.index(c)]
    }

    /// Occupancy at a signed coordinate; outside the grid is empty.
    #[inline]
    pub fn get_signed(&self, c: IVec3) -> bool {
        self.contains(c) && self.cells[self.index(c.as_uvec3())]
    }

    /// Sets whether cell `c` is occupied.
    #[inline]
    pub fn set(&mut self, c: UVec3, value: bool) {
        let i = self.index(c);
        self.cells[i] = value;
    }

    /// Whether the cell at memory index `i` is occupied.
    #[inline]
    pub fn get_index(&self, i: usize) -> bool {
        self.cells[i]
    }

    /// Sets whether the cell at memory index `i` is occupied.
    #[inline]
    pub fn set_index(&mut self, i: usize, value: bool) {
        self.cells[i] = value;
    }

    /// Occupied cells.
    pub fn count(&self) -> usize {
        self.cells.iter().filter(|&&c| c).count()
    }

    /// The lowest layer with an occupied cell.
    pub fn lowest_layer(&self) -> Option<u32> {
        let layer = self.dims.x as usize * self.dims.z as usize;
        self.cells
            .iter()
            .position(|&c| c)
            .map(|i| (i / layer.max(1)) as u32)
    }

    /// This grid without its `k` lowest layers: layer `k` becomes layer 0.
    pub fn lowered(&self, k: u32) -> Self {
        let k = k.min(self.dims.y);
        let layer = self.dims.x as usize * self.dims.z as usize;
        Self {
            dims: UVec3::new(self.dims.x, self.dims.y - k, self.dims.z),
            cells: self.cells[k as usize * layer..].to_vec(),
        }
    }

    /// The grid with each layer repeated `k` times: a voxel model's
    /// layers read as plate layers, three to the voxel.
    pub fn stretched(&self, k: u32) -> Self {
        let layer = self.dims.x as usize * self.dims.z as usize;
        let cells = self
            .cells
            .chunks(layer.max(1))
            .flat_map(|l| std::iter::repeat_n(l, k as usize).flatten().copied())
            .collect();
        Self {
            dims: UVec3::new(self.dims.x, self.dims.y * k, self.dims.z),
            cells,
        }
    }

    /// The grid with `k` empty layers put under it.
    pub fn raised(&self, k: u32) -> Self {
        let layer = self.dims.x as usize * self.dims.z as usize;
        let mut cells = vec![false; k as usize * layer];
        cells.extend_from_slice(&self.cells);
        Self {
            dims: UVec3::new(self.dims.x, self.dims.y + k, self.dims.z),
            cells,
        }
    }

    /// Occupied cells in index order (layer by layer).
    pub fn occupied(&self) -> impl Iterator<Item = UVec3> + '_ {
        self.cells
            .iter()
            .enumerate()
            .filter(|(_, c)| **c)
            .map(|(i, _)| self.coord(i))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn index_and_coord_are_inverse() {
        let g = VoxelGrid::new(UVec3::new(3, 4, 5));
        for i in 0..g.len() {
            assert_eq!(g.index(g.coord(i)), i);
        }
        assert_eq!(g.index(UVec3::new(1, 0, 0)), 1);
        assert_eq!(g.index(UVec3::new(0, 1, 0)), 15);
    }

    #[test]
    fn fit_counts_voxels_along_the_longest_axis() {
        let spec = GridSpec::fit(
            DVec3::ZERO,
            DVec3::new(12.0, 12.0, 6.0),
            12,
            VoxelAspect::Brick,
            Vertical::Bricks,
            1 << 20,
        )
        .unwrap();
        assert_eq!(spec.dims, UVec3::new(12, 10, 6));
        assert!((spec.voxel_size.y - 1.2).abs() < 1e-12);
        // The same model in plates: as wide, three layers to a brick's.
        let plates = GridSpec::fit(
            DVec3::ZERO,
            DVec3::new(12.0, 12.0, 6.0),
            12,
            VoxelAspect::Brick,
            Vertical::Mixed,
            1 << 20,
        )
        .unwrap();
        assert_eq!(plates.dims, UVec3::new(12, 30, 6));
        assert!((plates.voxel_size.y - 0.4).abs() < 1e-12);
        assert!(spec.origin.abs_diff_eq(DVec3::ZERO, 1e-9));
        let tall = GridSpec::fit(
            DVec3::ZERO,
            DVec3::new(1.0, 12.0, 1.0),
            10,
            VoxelAspect::Cube,
            Vertical::Bricks,
            1 << 20,
        )
        .unwrap();
        assert_eq!(tall.dims.y, 10);
    }

    #[test]
    fn fit_refuses_grids_over_budget() {
        let err = GridSpec::fit(
            DVec3::ZERO,
            DVec3::ONE,
            100,
            VoxelAspect::Cube,
            Vertical::Bricks,
            1000,
        )
        .unwrap_err();
        assert!(err.to_string().contains("1000000 cells"), "{err}");
        assert!(err.to_string().contains("--resolution"), "{err}");
    }
}
