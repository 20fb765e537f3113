//! Summary statistics of a recorded channel.
