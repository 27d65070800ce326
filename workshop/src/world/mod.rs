//! The workshop and its rules: what is fixed ([`Workspace`]: zones, blocks,
//! arms) and what changes ([`World`]: which block is where, what each gripper
//! holds), with the operations ([`Operation`]) that change it.
//!
//! - [`zone`]: a zone of the workspace ([`Zone`], [`ZoneId`]), drawn and
//!   named as a table;
//! - [`block`]: blocks and their properties (size, shape, fragile, cost);
//! - [`arm`]: arms and their reach, the operations an arm performs;
//! - [`rail`]: arms on a shared rail, which keep their order;
//! - [`workspace`]: the fixed description, and the static questions the
//!   rules ask;
//! - [`state`]: the arrangement, the rules that check and apply an
//!   operation, the events it emits and the invariants it keeps.
//!
//! Everything is re-exported here, so users write `workshop::world::Block`.

pub mod arm;
pub mod block;
pub mod rail;
pub mod state;
pub mod workspace;
pub mod zone;

pub use arm::{ActionKind, ArmId, Gripper, Hand, Operation, RobotArm, Travel, MOVE_ON_RAIL};
pub use block::{Block, BlockId, Colour, Shape};
pub use rail::{Rail, RailError};
pub use state::{ActionError, Event, Fact, InvariantError, Position, Spot, World};
pub use workspace::{
    is_count_name, is_valid_name, Workspace, WorkspaceError, MAX_ZONES, RESERVED_NAMES,
};
pub use zone::{Zone, ZoneId};
