//! The voxel stages chained as the pipeline runs them.

use super::cavities::fill_cavities;
use super::collar::add_collars;
use super::components::components;
use super::grid::{GridSpec, VoxelGrid};
use super::isolated::{self, Cleaning};
use super::plinth::Plinth;
use super::{box_sat, hollow, ray_parity, repair, solidify};
use crate::config::{Isolated, PreprocessConfig, VoxelMethod};
use crate::mesh::TriangleMesh;

/// The result of voxelizing: the method's raw grid, the solid grid that
/// preprocessing starts from, and the intermediate grids of each method.
#[derive(Debug, Clone)]
pub struct Voxelized {
    /// Where the grid sits in model space.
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
    /// Box surface voxels the hybrid added where the ray result has nothing
    /// beside them: parts thinner than a voxel.
    pub thin_added: usize,
}

/// Voxelizes `mesh` on `spec` by `method`, keeping each step's grid.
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
                thin_added: 0,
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
                thin_added: 0,
            }
        }
        VoxelMethod::Hybrid | VoxelMethod::SeedHybrid => {
            let (ray, shell) = std::thread::scope(|s| {
                let box_job = s.spawn(|| box_sat::voxelize(mesh, &spec));
                let ray = ray_parity::voxelize(mesh, &spec);
                (ray, box_job.join().expect("box voxelizer does not panic"))
            });
            let solid_box = solidify::solidify(&shell);
            let mut solid = ray.clone();
            let thin_added = if method == VoxelMethod::Hybrid {
                repair::add_thin_parts(&mut solid, &ray, &shell)
                    + repair::add_thin_box_parts(&mut solid, &solid_box)
            } else {
                0
            };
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
                thin_added,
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
        thin_added: 0,
    }
}

/// The clean and hollow grids and what preprocessing added and removed.
#[derive(Debug, Clone)]
pub struct Preprocessed {
    /// The solid after cleaning isolated parts.
    pub clean: VoxelGrid,
    /// The hollowed shell the automaton tiles (the clean solid when
    /// hollowing is off).
    pub hollow: VoxelGrid,
    /// Components found before cleaning, largest first (voxel counts).
    pub component_sizes: Vec<usize>,
    /// Parts joined to the body, removed, and their voxels.
    pub cleaning: Cleaning,
    /// Voxels of cavities enclosed in the solid, filled (`cavities`).
    pub cavities_filled: usize,
    /// Interior voxels put back so an overhang's floor runs on over the
    /// walls it meets (`collar`).
    pub hollow_collars: usize,
    /// Interior voxels put back to join shell parts that hollowing cut off.
    pub hollow_rejoined: usize,
    /// Voxels of cut-off parts dropped: shards, and parts no brick holds.
    pub hollow_cut_off: usize,
    /// The base laid under a model that would tip, if any.
    pub plinth: Option<Plinth>,
}

/// Cleans and hollows `solid` as `config` says.
pub fn preprocess(solid: &VoxelGrid, config: &PreprocessConfig) -> Preprocessed {
    let component_sizes = components(solid).sizes;
    let mode = config.isolated();
    let (mut clean, cleaning) = isolated::clean(solid, mode);
    let cavities_filled = fill_cavities(&mut clean);
    // Collars keep an overhang's floor over the walls it meets; hollowing
    // can still cut parts off the shell (a stem under a cap), and interior
    // voxels put back join them again.
    let (hollow, (collars, (rejoined, cut_off))) = if config.hollow {
        let mut shell = hollow::hollow(&clean, &config.shell);
        let collars = add_collars(&mut shell, &clean, &config.shell);
        let counts = hollow::reconnect(&mut shell, &clean, mode != Isolated::Keep);
        (shell, (collars, counts))
    } else {
        (clean.clone(), (0, (0, 0)))
    };
    Preprocessed {
        clean,
        hollow,
        component_sizes,
        cleaning,
        cavities_filled,
        hollow_collars: collars,
        hollow_rejoined: rejoined,
        hollow_cut_off: cut_off,
        plinth: None,
    }
}

/// Puts the model on the ground: every grid loses the empty layers below
/// the cleaned model, so its lowest voxel is in layer 0 and nothing
/// floats, and the placement moves up to match. Returns the layers
/// dropped.
pub fn ground(voxelized: &mut Voxelized, pre: &mut Preprocessed) -> u32 {
    let Some(k) = pre.clean.lowest_layer().filter(|&k| k > 0) else {
        return 0;
    };
    let v = voxelized;
    for grid in [&mut v.raw, &mut v.solid, &mut pre.clean, &mut pre.hollow]
        .into_iter()
        .chain(v.ray.as_mut())
        .chain(v.box_shell.as_mut())
        .chain(v.solid_box.as_mut())
    {
        *grid = grid.lowered(k);
    }
    v.spec.dims.y -= k;
    v.spec.origin.y += k as f64 * v.spec.voxel_size.y;
    k
}
