//! 6-connected voxel components ranked by size (the seed's VOXEL_CONN_COMP,
//! Definition 1).

use super::grid::VoxelGrid;
use glam::IVec3;

/// The six face neighbours of a voxel.
pub const NEIGHBOURS_6: [IVec3; 6] = [
    IVec3::new(-1, 0, 0),
    IVec3::new(1, 0, 0),
    IVec3::new(0, -1, 0),
    IVec3::new(0, 1, 0),
    IVec3::new(0, 0, -1),
    IVec3::new(0, 0, 1),
];

/// Offsets of the 3×3×3 neighbourhood, the voxel itself at 13, x
/// fastest: bit `b` of a mask over it is offset `b`.
pub const CUBE_OFFSETS: [IVec3; 27] = {
    let mut out = [IVec3::ZERO; 27];
    let mut b = 0;
    while b < 27 {
        out[b] = IVec3::new(
            (b % 3) as i32 - 1,
            ((b / 3) % 3) as i32 - 1,
            (b / 9) as i32 - 1,
        );
        b += 1;
    }
    out
};

/// The four face neighbours of a voxel within its layer.
pub const NEIGHBOURS_IN_LAYER: [IVec3; 4] = [IVec3::X, IVec3::NEG_X, IVec3::Z, IVec3::NEG_Z];

/// Component labels of a grid: rank 0 is the largest component.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct VoxelComponents {
    /// Per cell: the rank of its component, or `None` for empty cells.
    pub labels: Vec<Option<u32>>,
    /// Voxel count of each component, largest first.
    pub sizes: Vec<usize>,
}

/// The 6-connected components of `grid`'s occupied voxels.
pub fn components(grid: &VoxelGrid) -> VoxelComponents {
    let mut raw: Vec<Option<u32>> = vec![None; grid.len()];
    let mut sizes = Vec::new();
    let mut stack = Vec::new();
    for start in 0..grid.len() {
        if !grid.get_index(start) || raw[start].is_some() {
            continue;
        }
        let id = sizes.len() as u32;
        let mut size = 0;
        raw[start] = Some(id);
        stack.push(start);
        while let Some(i) = stack.pop() {
            size += 1;
            let c = grid.coord(i).as_ivec3();
            for d in NEIGHBOURS_6 {
                let n = c + d;
                if grid.get_signed(n) {
                    let j = grid.index(n.as_uvec3());
                    if raw[j].is_none() {
                        raw[j] = Some(id);
                        stack.push(j);
                    }
                }
            }
        }
        sizes.push(size);
    }
    // Rank by size, largest first; ties keep discovery order (deterministic).
    let mut order: Vec<u32> = (0..sizes.len() as u32).collect();
    order.sort_by_key(|&id| std::cmp::Reverse(sizes[id as usize]));
    let mut rank = vec![0u32; sizes.len()];
    for (r, &id) in order.iter().enumerate() {
        rank[id as usize] = r as u32;
    }
    VoxelComponents {
        labels: raw
            .into_iter()
            .map(|l| l.map(|id| rank[id as usize]))
            .collect(),
        sizes: order.iter().map(|&id| sizes[id as usize]).collect(),
    }
}

/// The grid with only its largest component, and how many were removed.
pub fn keep_largest(grid: &VoxelGrid) -> (VoxelGrid, VoxelComponents) {
    let comps = components(grid);
    let mut out = VoxelGrid::new(grid.dims());
    for (i, l) in comps.labels.iter().enumerate() {
        if *l == Some(0) {
            out.set_index(i, true);
        }
    }
    (out, comps)
}
