//! Phase 3's changes to the world through the rules' [`BrickStore`] trait.
//! (The other phases read the world through the pointer matrix, which is a
//! [`BrickGrid`] itself.)

use crate::brick::{
    ActiveLayer, BestMerge, Brick, BrickBundle, BrickColor, BrickDims, BrickEnergy, BrickGrid,
    BrickStore, GridPos, MergeFails, Occupancy, VoxelColors, split_pieces,
};
use crate::config::BrickLibrary;
use bevy::ecs::system::SystemParam;
use bevy::platform::collections::HashMap;
use bevy::prelude::*;

/// The plain brick of a brick entity's components, for the rules.
pub fn brick_of(pos: &GridPos, dims: &BrickDims, color: &BrickColor) -> Brick {
    Brick {
        pos: pos.0,
        dims: dims.0,
        color: *color,
    }
}

/// What phase 3 needs to change the world.
#[derive(SystemParam)]
pub struct BrickEdits<'w, 's> {
    /// Spawns and despawns brick entities.
    pub commands: Commands<'w, 's>,
    /// Which brick entity covers each voxel, kept in step with the spawns.
    pub occupancy: ResMut<'w, Occupancy>,
    /// The bricks, with every component but the failure count that a
    /// merge rewrites in place.
    pub bricks: Query<
        'w,
        's,
        (
            &'static mut GridPos,
            &'static mut BrickDims,
            &'static mut BrickColor,
            &'static mut BestMerge,
            &'static mut BrickEnergy,
        ),
    >,
    /// The failure counts on their own: most cells of every step count one
    /// more, and a look-up of one component costs a fraction of six.
    pub fails: Query<'w, 's, &'static mut MergeFails>,
}

/// Write access for the rules. A merge rewrites the first brick's entity in
/// place as the merged brick; the second's entity is kept as a spare, which
/// the next active brick the phase makes (a split's piece) takes over
/// instead of a spawn, and the spares left when the phase finishes are
/// despawned: a merge and a split each step would otherwise cost a despawn
/// and a spawn, the dearest things the phase does. Spawns and despawns are
/// deferred commands, so bricks spawned during this phase live in `fresh`
/// until the commands apply; the pointer matrix and the components of
/// existing bricks are updated at once, so later merges of the same phase
/// see them.
pub struct EcsStore<'a, 'w, 's> {
    edits: &'a mut BrickEdits<'w, 's>,
    /// The bricks spawned in this phase, with their failure counts.
    fresh: HashMap<Entity, u32>,
    /// Live active entities whose bricks this phase merged away: no voxel
    /// points at them.
    spare: Vec<Entity>,
    /// The layer being optimized: new bricks reaching into it are active.
    layer: i32,
}

impl<'a, 'w, 's> EcsStore<'a, 'w, 's> {
    /// A store that spawns the bricks it makes into the active `layer`.
    pub fn new(edits: &'a mut BrickEdits<'w, 's>, layer: i32) -> Self {
        Self {
            edits,
            layer,
            fresh: HashMap::default(),
            spare: Vec::new(),
        }
    }

    /// Writes the failure counts of the bricks spawned in this phase as
    /// components, and despawns the spares no new brick took over.
    pub fn finish(self) {
        for (entity, fails) in self.fresh {
            if fails > 0 {
                self.edits.commands.entity(entity).insert(MergeFails(fails));
            }
        }
        for entity in self.spare {
            self.edits.commands.entity(entity).despawn();
        }
    }

    /// Whether `brick` reaches into the active layer, so that its entity is
    /// active (a split tall brick's pieces above and below are not, so
    /// nothing outside the layer's snapshot window ever changes).
    fn in_layer(&self, brick: &Brick) -> bool {
        brick.pos.y <= self.layer && self.layer < brick.end().y
    }

    /// Places a brick this phase makes: on a spare entity when it is active
    /// and one is left, else on a new entity.
    fn make(&mut self, brick: Brick) -> Entity {
        let active = self.in_layer(&brick);
        if active && let Some(entity) = self.spare.pop() {
            self.reshape(entity, brick);
            return entity;
        }
        // One bundle: inserting `ActiveLayer` afterwards would move the new
        // entity to a second archetype.
        let bundle = BrickBundle::new(brick);
        let entity = if active {
            self.edits.commands.spawn((bundle, ActiveLayer)).id()
        } else {
            self.edits.commands.spawn(bundle).id()
        };
        self.edits.occupancy.place(&brick, entity);
        self.fresh.insert(entity, 0);
        entity
    }

    /// Makes the live brick `entity` into `brick` with fresh counters,
    /// keeping its entity and its row in its table: a merge or a split
    /// costs one spawn fewer, and an active brick stays active.
    fn reshape(&mut self, entity: Entity, brick: Brick) {
        let BrickBundle {
            pos,
            dims,
            color,
            fails,
            best,
            energy,
        } = BrickBundle::new(brick);
        let mut c = self.edits.bricks.get_mut(entity).expect("live brick");
        (*c.0, *c.1, *c.2, *c.3, *c.4) = (pos, dims, color, best, energy);
        *self.edits.fails.get_mut(entity).expect("live brick") = fails;
        self.edits.occupancy.place(&brick, entity);
    }

    /// Takes a brick out of the matrix. An active brick that was there
    /// before the phase becomes a spare; one spawned in the phase, whose
    /// spawn is still a command, or one outside the layer is despawned.
    fn retire(&mut self, entity: Entity) {
        let brick = self.brick(entity);
        self.edits.occupancy.remove(&brick);
        if self.fresh.remove(&entity).is_none() && self.in_layer(&brick) {
            self.spare.push(entity);
        } else {
            self.edits.commands.entity(entity).despawn();
        }
    }
}

impl BrickGrid for EcsStore<'_, '_, '_> {
    type Key = Entity;

    fn key_at(&self, c: IVec3) -> Option<Entity> {
        self.edits.occupancy.get(c)
    }

    fn brick(&self, key: Entity) -> Brick {
        self.edits.occupancy.brick(key)
    }
}

impl BrickStore for EcsStore<'_, '_, '_> {
    fn count_failure(&mut self, key: Entity) -> u32 {
        // A brick spawned in this phase is not in the query until its spawn
        // applies.
        let fails = match self.edits.fails.get_mut(key) {
            Ok(f) => &mut f.into_inner().0,
            Err(_) => self.fresh.get_mut(&key).expect("a brick of this phase"),
        };
        *fails += 1;
        *fails
    }

    fn merge(&mut self, a: Entity, b: Entity, merged: Brick) -> Entity {
        self.retire(b);
        if self.fresh.contains_key(&a) {
            // Not spawned yet, so not rewritable in place.
            self.retire(a);
            return self.make(merged);
        }
        self.reshape(a, merged);
        a
    }

    fn split(&mut self, key: Entity, colors: &VoxelColors, library: &BrickLibrary) {
        let brick = self.brick(key);
        let pieces = split_pieces(&brick, library, colors);
        // The brick's entity becomes its first piece in the active layer
        // (a tall brick's pieces above and below are not active).
        let active = |p: &Brick| p.pos.y <= self.layer && self.layer < p.end().y;
        let reshaped = match pieces.iter().position(active) {
            Some(k) if !self.fresh.contains_key(&key) => {
                self.reshape(key, pieces[k]);
                Some(k)
            }
            _ => {
                self.retire(key);
                None
            }
        };
        for (i, &piece) in pieces.iter().enumerate() {
            if Some(i) != reshaped {
                self.make(piece);
            }
        }
    }
}

/// Spawns a brick outside phase 3 (initial layout, restoring a snapshot).
pub fn spawn_brick(commands: &mut Commands, occupancy: &mut Occupancy, brick: Brick) -> Entity {
    let entity = commands.spawn(BrickBundle::new(brick)).id();
    occupancy.place(&brick, entity);
    entity
}
