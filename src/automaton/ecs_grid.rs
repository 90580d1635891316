//! Phase 3's changes to the world through the rules' [`BrickStore`] trait.
//! (The other phases read the world through the pointer matrix, which is a
//! [`BrickGrid`] itself.)

use crate::brick::{
    ActiveLayer, BestMerge, Brick, BrickBundle, BrickColor, BrickDims, BrickEnergy, BrickGrid,
    BrickStore, GridPos, MergeFails, Occupancy, VoxelColors,
};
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
    /// The bricks, with every component a merge rewrites in place.
    pub bricks: Query<
        'w,
        's,
        (
            &'static mut GridPos,
            &'static mut BrickDims,
            &'static mut BrickColor,
            &'static mut MergeFails,
            &'static mut BestMerge,
            &'static mut BrickEnergy,
        ),
    >,
}

/// Write access for the rules. A merge rewrites the first brick's entity in
/// place as the merged brick and despawns the second. Spawns and despawns
/// are deferred commands, so bricks made during this phase (a split's
/// pieces) live in `fresh` until the commands apply; the pointer matrix and
/// the components of existing bricks are updated at once, so later merges
/// of the same phase see them.
pub struct EcsStore<'a, 'w, 's> {
    edits: &'a mut BrickEdits<'w, 's>,
    /// The bricks spawned in this phase, with their failure counts.
    fresh: HashMap<Entity, u32>,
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
        }
    }

    /// Writes the failure counts of the bricks made in this phase as
    /// components.
    pub fn finish(self) {
        for (entity, fails) in self.fresh {
            if fails > 0 {
                self.edits.commands.entity(entity).insert(MergeFails(fails));
            }
        }
    }

    /// Spawns a brick of this phase; it is active when it reaches into the
    /// active layer (a split tall brick's pieces above and below are not,
    /// so nothing outside the layer's snapshot window ever changes).
    fn spawn(&mut self, brick: Brick) -> Entity {
        // One bundle: inserting `ActiveLayer` afterwards would move the new
        // entity to a second archetype.
        let bundle = BrickBundle::new(brick);
        let entity = if brick.pos.y <= self.layer && self.layer < brick.end().y {
            self.edits.commands.spawn((bundle, ActiveLayer)).id()
        } else {
            self.edits.commands.spawn(bundle).id()
        };
        self.edits.occupancy.place(&brick, entity);
        self.fresh.insert(entity, 0);
        entity
    }

    /// Makes the existing brick `entity` into `brick` with fresh counters,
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
        (*c.0, *c.1, *c.2, *c.3, *c.4, *c.5) = (pos, dims, color, fails, best, energy);
        self.edits.occupancy.place(&brick, entity);
    }

    fn despawn(&mut self, entity: Entity) {
        let brick = self.brick(entity);
        self.edits.occupancy.remove(&brick);
        self.fresh.remove(&entity);
        self.edits.commands.entity(entity).despawn();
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
        // A brick of this phase is not in the query until its spawn applies.
        let fails = match self.edits.bricks.get_mut(key) {
            Ok((_, _, _, f, ..)) => &mut f.into_inner().0,
            Err(_) => self.fresh.get_mut(&key).expect("a brick of this phase"),
        };
        *fails += 1;
        *fails
    }

    fn merge(&mut self, a: Entity, b: Entity, merged: Brick) -> Entity {
        self.despawn(b);
        if self.fresh.contains_key(&a) {
            // Not spawned yet, so not rewritable in place.
            self.despawn(a);
            return self.spawn(merged);
        }
        self.reshape(a, merged);
        a
    }

    fn split(&mut self, key: Entity, colors: &VoxelColors) {
        let brick = self.brick(key);
        let unit = |c: IVec3| Brick::unit(c, colors.color_at(c));
        // The brick's entity becomes its first piece in the active layer
        // (a tall brick's pieces above and below are not active).
        let reshaped = match brick.cells().find(|c| c.y == self.layer) {
            Some(k) if !self.fresh.contains_key(&key) => {
                self.reshape(key, unit(k));
                Some(k)
            }
            _ => {
                self.despawn(key);
                None
            }
        };
        for c in brick.cells().filter(|&c| Some(c) != reshaped) {
            self.spawn(unit(c));
        }
    }
}

/// Spawns a brick outside phase 3 (initial layout, restoring a snapshot).
pub fn spawn_brick(commands: &mut Commands, occupancy: &mut Occupancy, brick: Brick) -> Entity {
    let entity = commands.spawn(BrickBundle::new(brick)).id();
    occupancy.place(&brick, entity);
    entity
}
