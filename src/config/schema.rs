//! The shape of `config/default.ron`. Unknown fields are rejected so a typo
//! never silently falls back to a default.

use glam::DVec3;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// The pipeline's parameters, one section per stage, as `config/default.ron`
/// writes them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PipelineConfig {
    /// The voxel grid: resolution, up axis, voxel shape, memory guard.
    pub grid: GridConfig,
    /// How a mesh becomes voxels.
    pub voxelize: VoxelizeConfig,
    /// Cleaning and hollowing the voxels.
    pub preprocess: PreprocessConfig,
    /// The cellular automaton.
    pub optimizer: OptimizerConfig,
    /// The seed's refinement after the automaton.
    pub refine: RefineConfig,
    /// Joining the layout into one piece.
    pub connect: ConnectConfig,
    /// Building instructions and output files.
    pub instruct: InstructConfig,
    /// Whether the sculpture stands, and repairing it where it would not.
    /// Configs written before the stage existed leave it out and get the
    /// defaults.
    #[serde(default)]
    pub stability: StabilityConfig,
    /// Painting the sculpture in the model's colours. Configs written
    /// before colour existed leave it out and get the defaults.
    #[serde(default)]
    pub color: ColorConfig,
    /// The brick library file, relative to the config file.
    pub bricks: PathBuf,
    /// The bricks the user owns (RON, Rebrickable CSV or BrickLink XML),
    /// relative to the config file; `None`: unlimited, and the outputs say
    /// what to buy.
    #[serde(default)]
    pub inventory: Option<PathBuf>,
}

/// Where the colours of the sculpture come from and how they are matched.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ColorConfig {
    /// Whether the model's own colours are used.
    pub source: ColorSource,
    /// Paint every visible voxel this LDraw colour, whatever the model has.
    pub single: Option<u16>,
    /// The palette file, relative to the config file; `None`: the built-in
    /// `config/colors/lego-solid.ron`.
    pub palette: Option<PathBuf>,
    /// Use only these LDraw codes of the palette; empty: all of them.
    pub use_only: Vec<u16>,
    /// Error diffusion over the surface instead of nearest colours alone.
    pub dither: bool,
    /// With an inventory: a colour the user does not own may become the
    /// nearest owned one when that is at most this far (CIEDE2000).
    pub max_substitution: f64,
}

impl Default for ColorConfig {
    fn default() -> Self {
        Self {
            source: ColorSource::Auto,
            single: None,
            palette: None,
            use_only: Vec::new(),
            dither: false,
            max_substitution: 10.0,
        }
    }
}

/// Whether the model's own colours are used.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
pub enum ColorSource {
    /// Whatever the model has: texture, vertex colours, materials, palette.
    Auto,
    /// No colour: every brick in `instruct.default_color`.
    None,
}

/// The voxel grid the model is sampled on.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GridConfig {
    /// Voxels along the longest axis of the model (measured in voxels, so a
    /// tall model at `Brick` aspect gets fewer layers than columns).
    pub resolution: u32,
    /// Which axis of the input points up.
    pub up: UpAxis,
    /// The shape of a voxel: a brick's proportions or a cube.
    pub voxel_aspect: VoxelAspect,
    /// What one voxel layer is: a brick's height, or a plate's (a third)
    /// with bricks or plates or both on it. Older configs without it build
    /// in bricks, as they did.
    #[serde(default)]
    pub vertical: Vertical,
    /// Refuse grids with more cells than this (memory guard).
    pub max_cells: u64,
}

impl GridConfig {
    /// A voxel layer's height over a voxel's width.
    pub fn layer_height(&self) -> f64 {
        self.voxel_aspect.height_ratio() * self.vertical.plates_per_layer() as f64 / 3.0
    }
}

/// Which way of the input points up.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, clap::ValueEnum)]
pub enum UpAxis {
    /// The format's own convention (Y for OBJ, PLY and glTF by their
    /// specification, Z for STL and MagicaVoxel) when the model stands that
    /// way; otherwise whichever of the six directions stands on the largest
    /// base.
    Auto,
    /// The input's +x axis points up.
    X,
    /// The input's +y axis points up.
    Y,
    /// The input's +z axis points up.
    Z,
    /// The input's −x axis points up.
    #[value(name = "-x")]
    NegX,
    /// The input's −y axis points up: the model stands on its head.
    #[value(name = "-y")]
    NegY,
    /// The input's −z axis points up.
    #[value(name = "-z")]
    NegZ,
}

impl UpAxis {
    /// The six directions, in the order `Auto` tries them after the
    /// convention.
    pub const DIRECTIONS: [UpAxis; 6] = [
        UpAxis::Y,
        UpAxis::Z,
        UpAxis::X,
        UpAxis::NegY,
        UpAxis::NegZ,
        UpAxis::NegX,
    ];

    /// This direction, or the format's own `native` one for `Auto`.
    pub fn resolve(self, native: UpAxis) -> UpAxis {
        match self {
            UpAxis::Auto => native,
            axis => axis,
        }
    }

    /// How it is written on the command line: `+z`, `-x`; `auto`.
    pub fn name(self) -> &'static str {
        match self {
            UpAxis::Auto => "auto",
            UpAxis::X => "+x",
            UpAxis::Y => "+y",
            UpAxis::Z => "+z",
            UpAxis::NegX => "-x",
            UpAxis::NegY => "-y",
            UpAxis::NegZ => "-z",
        }
    }

    /// The rotation (never a mirror) that turns this direction to +y, the
    /// grid's layer axis, applied to `p`. `Auto` leaves `p` as it is.
    pub fn turn(self, p: DVec3) -> DVec3 {
        match self {
            UpAxis::Y | UpAxis::Auto => p,
            // 180° about x.
            UpAxis::NegY => DVec3::new(p.x, -p.y, -p.z),
            // −90° about x: +z → +y, +y → −z.
            UpAxis::Z => DVec3::new(p.x, p.z, -p.y),
            // +90° about x: −z → +y.
            UpAxis::NegZ => DVec3::new(p.x, -p.z, p.y),
            // +90° about z: +x → +y, +y → −x.
            UpAxis::X => DVec3::new(-p.y, p.x, p.z),
            // −90° about z: −x → +y.
            UpAxis::NegX => DVec3::new(p.y, -p.x, p.z),
        }
    }

    /// The inverse of `turn`: from the upright frame back to the input's.
    pub fn unturn(self, p: DVec3) -> DVec3 {
        match self {
            UpAxis::Y | UpAxis::Auto => p,
            UpAxis::NegY => DVec3::new(p.x, -p.y, -p.z),
            UpAxis::Z => DVec3::new(p.x, -p.z, p.y),
            UpAxis::NegZ => DVec3::new(p.x, p.z, -p.y),
            UpAxis::X => DVec3::new(p.y, -p.x, p.z),
            UpAxis::NegX => DVec3::new(-p.y, p.x, p.z),
        }
    }
}

/// What the sculpture is built of, which sets the height of a voxel layer.
#[derive(
    Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize, clap::ValueEnum,
)]
pub enum Vertical {
    /// Bricks only; a layer is a brick high (the seed's grid).
    #[default]
    Bricks,
    /// Plates only; a layer is a plate high (a third of a brick).
    Plates,
    /// Plates where the surface changes within a brick's height, bricks
    /// where three plate layers would be stacked the same anyway; a layer
    /// is a plate high.
    Mixed,
}

impl Vertical {
    /// Plates in the height of one voxel layer.
    pub fn plates_per_layer(self) -> u32 {
        match self {
            Vertical::Bricks => 3,
            Vertical::Plates | Vertical::Mixed => 1,
        }
    }
}

/// The shape of a voxel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum VoxelAspect {
    /// Voxel height = 1.2 × width: a LEGO brick is 9.6 mm tall and 8 mm wide.
    Brick,
    /// Cubic voxels, as the seed thesis used.
    Cube,
}

impl VoxelAspect {
    /// Height of a voxel divided by its width.
    pub fn height_ratio(self) -> f64 {
        match self {
            VoxelAspect::Brick => 1.2,
            VoxelAspect::Cube => 1.0,
        }
    }
}

/// How a mesh becomes voxels.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VoxelizeConfig {
    /// The voxelization method.
    pub method: VoxelMethod,
}

/// A voxelization method (the seed's chapter 3.2, and a hybrid of our own).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
pub enum VoxelMethod {
    /// Ray parity along X, Y and Z with a 2-of-3 vote.
    Ray,
    /// Box–triangle overlap (separating axes) of the surface, then solidified.
    Box,
    /// The ray result with the box surface wherever no ray voxel lies
    /// beside it (parts thinner than a voxel), repaired from the solid box
    /// result: the default.
    Hybrid,
    /// The seed's hybrid: the ray result repaired from the solid box result
    /// (Algorithms 3 and 4), which loses parts thinner than a voxel.
    SeedHybrid,
}

/// Cleaning the voxels before the automaton.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PreprocessConfig {
    /// What to do with parts not face-connected to the main body.
    #[serde(default)]
    pub isolated: Isolated,
    /// Before `isolated`: `true` is `Remove`, `false` is `Keep`. Read so
    /// older configs keep working; a config may not give both.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub remove_isolated: Option<bool>,
    /// Hollow the model to a shell of `shell` thickness.
    pub hollow: bool,
    /// The shell's thickness from each side.
    pub shell: ShellThickness,
}

/// Parts of the solid that touch the main body only along an edge or at a
/// corner, or not at all.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Isolated {
    /// Leave them: they become loose parts the report names.
    Keep,
    /// Add the fewest voxels that give an edge or corner contact a face
    /// contact (preferring hidden ones); remove parts farther away.
    #[default]
    Join,
    /// Keep only the largest face-connected part (the seed).
    Remove,
}

impl PreprocessConfig {
    /// The cleaning in force, reading the older `remove_isolated` too.
    pub fn isolated(&self) -> Isolated {
        match self.remove_isolated {
            Some(true) => Isolated::Remove,
            Some(false) => Isolated::Keep,
            None => self.isolated,
        }
    }
}

/// Shell thickness in voxels, seen from each of the six axis directions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShellThickness {
    /// Seen from −x.
    pub neg_x: i32,
    /// Seen from +x.
    pub pos_x: i32,
    /// Seen from below.
    pub bottom: i32,
    /// Seen from above.
    pub top: i32,
    /// Seen from −z.
    pub neg_z: i32,
    /// Seen from +z.
    pub pos_z: i32,
}

impl ShellThickness {
    /// The same thickness `t` from every side.
    pub fn uniform(t: i32) -> Self {
        Self {
            neg_x: t,
            pos_x: t,
            bottom: t,
            top: t,
            neg_z: t,
            pos_z: t,
        }
    }

    /// Thickness seen by a ray travelling along `axis` in the positive
    /// (`positive = true`) or negative direction: a ray travelling +x enters
    /// through the −x side.
    pub fn for_ray(&self, axis: usize, positive: bool) -> i32 {
        match (axis, positive) {
            (0, true) => self.neg_x,
            (0, false) => self.pos_x,
            (1, true) => self.bottom,
            (1, false) => self.top,
            (2, true) => self.neg_z,
            _ => self.pos_z,
        }
    }

    /// Each side's thickness with its field name, for messages.
    pub fn named(&self) -> [(&'static str, i32); 6] {
        [
            ("neg_x", self.neg_x),
            ("pos_x", self.pos_x),
            ("bottom", self.bottom),
            ("top", self.top),
            ("neg_z", self.neg_z),
            ("pos_z", self.pos_z),
        ]
    }
}

/// The cellular automaton's parameters (the seed's chapter 3.3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OptimizerConfig {
    /// Time steps per layer (the seed's MAX_ITERATION).
    pub max_iterations: u32,
    /// Failed merges before a brick may split (MERGE_FAIL_LIMIT).
    pub merge_fail_limit: u32,
    /// The seed of every random choice: the same seed gives the same layout.
    pub seed: u64,
    /// Probe the cells of large layers in parallel (small ones cost more
    /// to hand out to threads than to probe); the result is the same
    /// either way.
    pub parallel_probe: bool,
    /// The energy's weights.
    pub weights: EnergyWeights,
}

/// The weights of Definition 6 of the seed thesis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnergyWeights {
    /// Per brick.
    pub num_bricks: f64,
    /// Per vertical neighbour whose long axis crosses the brick's.
    pub dir_altern: f64,
    /// Per unit of outline shared with a vertical neighbour.
    pub same_vedge: f64,
    /// Per distinct vertical neighbour.
    pub num_conn_bricks: f64,
    /// Per stud of those neighbours' footprints.
    pub area_conn_bricks: f64,
    /// Per distinct colour among them.
    pub num_distinct_color: f64,
}

/// The seed's post-optimization refinement.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RefineConfig {
    /// Run the refinement at all.
    pub enabled: bool,
    /// Where the L-conflict pass may add voxels.
    pub l_conflicts: LConflictFill,
    /// Split and merge bricks so the layout uses no more of a type than the
    /// inventory holds.
    pub fit_quantities: bool,
}

/// Where the L-conflict pass may add a voxel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum LConflictFill {
    /// Wherever the conflict is, as the seed does (may add surface voxels).
    Anywhere,
    /// Only where the solid model had a voxel (inside the hollow shell), so
    /// the visible surface never changes.
    Inside,
    /// Never add voxels.
    Never,
}

/// Building instructions and output files.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InstructConfig {
    /// At most this many bricks per building step.
    pub bricks_per_step: u32,
    /// LDraw colour code for bricks without a colour of their own.
    pub default_color: u16,
    /// The `0 Author:` line of the LDraw file.
    pub author: String,
}

/// What the sculpture stands on.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
pub enum Support {
    /// The ground only pushes: a sculpture that leans too far tips over.
    #[default]
    Table,
    /// The ground's knobs hold like any knob.
    Baseplate,
}

/// Whether a base is laid under the model.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
pub enum Base {
    /// A plinth where the model would tip on the table, on whichever side
    /// stands best; none on a baseplate, whose knobs hold it.
    #[default]
    Auto,
    /// Never: a model that tips is reported as it is.
    None,
    /// Always a plinth: two layers of bricks under the model.
    Plinth,
}

/// The stability stage after connect.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct StabilityConfig {
    /// Analyse the forces; off, `build` judges by connection alone.
    pub enabled: bool,
    /// What the sculpture stands on.
    pub support: Support,
    /// Re-tile around joints over capacity and add hidden supports where
    /// that lowers the largest share of capacity used.
    pub repair: bool,
    /// At most this many repair rounds, each one analysis or a few.
    pub max_repairs: u32,
    /// Sculptures of more bricks are not analysed (the verdict says so):
    /// with the certificate, the dragon of the corpus (15,554 bricks)
    /// takes 15 s on two cores, and the time grows faster than the size.
    /// Below it, the memory guard still refuses a program the free memory
    /// cannot hold.
    pub max_bricks: u32,
    /// Support voxels below a foot that does not reach the ground, which
    /// add bricks the model does not have (counted in the report).
    pub ground_supports: bool,
    /// Whether a base is laid under the model: `Auto` only where it would
    /// tip on the table as it stands.
    pub base: Base,
    /// The LDraw colour of the base's bricks (0: Black).
    pub base_color: u16,
    /// The force model's constants, relative to the config file; `None`:
    /// the built-in `config/stability/stablelego.ron`.
    pub physics: Option<PathBuf>,
}

impl Default for StabilityConfig {
    fn default() -> Self {
        Self {
            enabled: true,
            support: Support::Table,
            repair: true,
            max_repairs: 20,
            max_bricks: 100_000,
            ground_supports: false,
            base: Base::Auto,
            base_color: 0,
            physics: None,
        }
    }
}

/// The connect stage after refinement.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConnectConfig {
    /// Re-lay bricks at component boundaries until the sculpture is one piece.
    pub enabled: bool,
    /// At most this many re-layout rounds (each joins at least two components).
    pub max_rounds: u32,
    /// At most this many window searches in all: bounds the stage's work.
    pub max_searches: u32,
    /// At most this many weak points tried for re-tiling away.
    pub max_reinforcements: u32,
    /// Where a part provably cannot join, add a column of voxels that
    /// hollowing removed (never one on the surface) to hold it.
    pub bridging: bool,
}
