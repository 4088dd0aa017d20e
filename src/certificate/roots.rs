//! Claim types of this stage (placeholder until the stage's owner defines them).

use serde::{Deserialize, Serialize};

/// Placeholder; replaced by the stage's owner.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct RootCountClaim {}
