//! The voxel stages chained as the pipeline runs them.

use super::components::keep_largest;
use super::grid::{GridSpec, VoxelGrid};
use super::{box_sat, hollow, ray_parity, repair, solidify};
use crate::config::{PreprocessConfig, VoxelMethod};
use crate::mesh::TriangleMesh;

/// The result of voxelizing: the method's raw grid, the solid grid that
/// preprocessing starts from, and the intermediate grids of each method.
#[derive(Debug, Clone)]
pub struct Voxelized {
    pub spec: GridSpec,
    /// Ray parity result (Ray and Hybrid).
    pub ray: Option<VoxelGrid>,
    /// Box–triangle shell (Box and Hybrid).
    pub box_shell: Option<VoxelGrid>,
    /// The shell solidified (Box and Hybrid).
    pub solid_box: Option<VoxelGrid>,
    /// What the chosen method produced before any repair.
    pub raw: VoxelGrid,
    /// After solidifying or repairing: the input of preprocessing.
    pub solid: VoxelGrid,
    /// Voxels the hybrid connectivity repair added.
    pub connectivity_added: usize,
    /// Voxels the hole filling added.
    pub holes_filled: usize,
}

pub fn voxelize_mesh(mesh: &TriangleMesh, spec: GridSpec, method: VoxelMethod) -> Voxelized {
    match method {
        VoxelMethod::Ray => {
            let ray = ray_parity::voxelize(mesh, &spec);
            Voxelized {
                spec,
                raw: ray.clone(),
                solid: ray.clone(),
                ray: Some(ray),
                box_shell: None,
                solid_box: None,
                connectivity_added: 0,
                holes_filled: 0,
            }
        }
        VoxelMethod::Box => {
            let shell = box_sat::voxelize(mesh, &spec);
            let solid = solidify::solidify(&shell);
            Voxelized {
                spec,
                raw: shell.clone(),
                solid: solid.clone(),
                ray: None,
                box_shell: Some(shell),
                solid_box: Some(solid),
                connectivity_added: 0,
                holes_filled: 0,
            }
        }
        VoxelMethod::Hybrid => {
            let (ray, shell) = std::thread::scope(|s| {
                let box_job = s.spawn(|| box_sat::voxelize(mesh, &spec));
                let ray = ray_parity::voxelize(mesh, &spec);
                (ray, box_job.join().expect("box voxelizer does not panic"))
            });
            let solid_box = solidify::solidify(&shell);
            let mut solid = ray.clone();
            let connectivity_added = repair::repair_connectivity(&mut solid, &solid_box);
            let holes_filled = repair::fill_holes(&mut solid, &solid_box);
            Voxelized {
                spec,
                raw: ray.clone(),
                solid,
                ray: Some(ray),
                box_shell: Some(shell),
                solid_box: Some(solid_box),
                connectivity_added,
                holes_filled,
            }
        }
    }
}

/// Voxel input is its own reference for the repairs, as the seed describes.
pub fn repair_voxel_input(spec: GridSpec, input: VoxelGrid) -> Voxelized {
    let mut solid = input.clone();
    let connectivity_added = repair::repair_connectivity(&mut solid, &input);
    let holes_filled = repair::fill_holes(&mut solid, &input);
    Voxelized {
        spec,
        raw: input,
        solid,
        ray: None,
        box_shell: None,
        solid_box: None,
        connectivity_added,
        holes_filled,
    }
}

/// The clean and hollow grids and what preprocessing removed.
#[derive(Debug, Clone)]
pub struct Preprocessed {
    pub clean: VoxelGrid,
    pub hollow: VoxelGrid,
    /// Components found before cleaning, largest first (voxel counts).
    pub component_sizes: Vec<usize>,
    /// Components (and their voxels) dropped by the cleaning.
    pub components_removed: usize,
    pub voxels_removed: usize,
    /// Voxels of shell pieces that hollowing cut off and cleaning removed.
    pub hollow_cut_off: usize,
}

pub fn preprocess(solid: &VoxelGrid, config: &PreprocessConfig) -> Preprocessed {
    let (largest, comps) = keep_largest(solid);
    let (clean, components_removed, voxels_removed) = if config.remove_isolated {
        let removed: usize = comps.sizes.iter().skip(1).sum();
        (largest, comps.sizes.len().saturating_sub(1), removed)
    } else {
        (solid.clone(), 0, 0)
    };
    // Hollowing can cut thin parts off the shell; those go too.
    let (hollow, cut_off) = if config.hollow {
        let shell = hollow::hollow(&clean, &config.shell);
        if config.remove_isolated {
            let (largest, comps) = keep_largest(&shell);
            let cut: usize = comps.sizes.iter().skip(1).sum();
            (largest, cut)
        } else {
            (shell, 0)
        }
    } else {
        (clean.clone(), 0)
    };
    Preprocessed {
        clean,
        hollow,
        component_sizes: comps.sizes,
        components_removed,
        voxels_removed,
        hollow_cut_off: cut_off,
    }
}
