//! Helpers shared by the world's integration tests.

use rand::rngs::StdRng;
use rand::Rng;
use workshop::world::{ArmId, BlockId, Operation, World, ZoneId};

/// A random well-typed operation of `w`'s workspace (ids in range).
pub fn random_op(w: &World, rng: &mut StdRng) -> Operation {
    let ws = w.workspace();
    let arm = ArmId(rng.gen_range(0..ws.arms().len()) as u32);
    let block = BlockId(rng.gen_range(0..ws.blocks().len()) as u32);
    let other = BlockId(rng.gen_range(0..ws.blocks().len()) as u32);
    let zone = ZoneId(rng.gen_range(0..ws.zones().len()) as u32);
    match rng.gen_range(0..4) {
        0 => Operation::PickUp { arm, block, zone },
        1 => Operation::PutDown { arm, block, zone },
        2 => Operation::Stack {
            arm,
            top: block,
            bottom: other,
            zone,
        },
        _ => Operation::Unstack {
            arm,
            top: block,
            bottom: other,
            zone,
        },
    }
}
