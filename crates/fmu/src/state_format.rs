//! The serialized FMU state (`fmi3SerializeFMUState`, `fmi2SerializeFMUstate`): a header that
//! says whose state it is, then the state.
//!
//! | bytes | what |
//! | --- | --- |
//! | 8 | the magic `kangaroo` |
//! | 4 | the format version, [`FORMAT_VERSION`] (u32, little-endian) |
//! | 1 + n | the instantiation token of the FMU that wrote it (length n as one byte, then UTF-8) |
//! | 8 | the payload's length (u64, little-endian) |
//! | 4 | the payload's CRC-32 (u32, little-endian) |
//! | … | the payload: the [`FmuState`] in postcard's encoding |
//!
//! The token is the FMU's GUID, a hash of this crate's version and the model file in
//! `resources/`, so a state is read back only by an instance of the same FMU (of either FMI
//! version); the length and the checksum refuse a truncated or altered buffer. The payload
//! holds what [`FmuState`] holds, with the co-simulation as its [`CoSimState`], which is
//! loaded into a co-simulation built anew from the state's parameters: every number is the
//! saved one, bit for bit. Every refusal names what differs.

use crate::fmu_state::FmuState;
use crate::instance::{COMMAND_SLOTS, FmuError, Instance, ROAD_SLOTS, State, Stepper, err};
use crate::variables::{DYNAMICS, DYNAMICS_LEVELS, actuation_value};
use kangaroo_sim::{Actuation, CoSimState, VehicleCoSimState};
use serde::{Deserialize, Serialize};

/// The first bytes of a serialized state.
const MAGIC: &[u8; 8] = b"kangaroo";

/// The version of the layout this crate writes and reads (2: the half car's co-simulation, six
/// road and command inputs).
pub const FORMAT_VERSION: u32 = 2;

/// A co-simulation's state as data: the leg's or a half car's.
#[derive(Serialize, Deserialize)]
enum SimState {
    Leg(Box<CoSimState>),
    Vehicle(Box<VehicleCoSimState>),
}

/// What the payload holds: an [`FmuState`] with its co-simulation as data.
#[derive(Serialize, Deserialize)]
struct Payload {
    state: State,
    params: Vec<f64>,
    actuation: i64,
    dynamics: String,
    road: [f64; ROAD_SLOTS],
    commands: [f64; COMMAND_SLOTS],
    pressures_bar: [f64; 3],
    start_time: f64,
    sim: Option<SimState>,
}

impl Instance {
    /// `saved` as bytes (the layout of this module).
    pub fn serialize_state(&self, saved: &FmuState) -> Result<Vec<u8>, FmuError> {
        let payload = Payload {
            state: saved.state,
            params: saved.params.clone(),
            actuation: actuation_value(saved.actuation),
            dynamics: saved.dynamics.into(),
            road: saved.road,
            commands: saved.commands,
            pressures_bar: saved.pressures_bar,
            start_time: saved.start_time,
            sim: saved.sim.as_ref().map(|s| match s {
                Stepper::Leg(s) => SimState::Leg(Box::new(s.state())),
                Stepper::Vehicle(s) => SimState::Vehicle(Box::new(s.state())),
            }),
        };
        let body = postcard::to_allocvec(&payload)
            .map_err(|e| FmuError(format!("FMUState: cannot be serialized ({e})")))?;
        let token = self.token();
        let token_len = u8::try_from(token.len()).map_err(|_| {
            FmuError(format!(
                "instantiation token {token:?}: longer than 255 bytes"
            ))
        })?;
        let mut out = Vec::with_capacity(25 + token.len() + body.len());
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        out.push(token_len);
        out.extend_from_slice(token.as_bytes());
        out.extend_from_slice(&(body.len() as u64).to_le_bytes());
        out.extend_from_slice(&crc32fast::hash(&body).to_le_bytes());
        out.extend_from_slice(&body);
        Ok(out)
    }

    /// The state serialized in `bytes` by an instance of the same FMU, checked against this
    /// instance (header, token, length, checksum, and the payload against the model).
    pub fn deserialize_state(&self, bytes: &[u8]) -> Result<FmuState, FmuError> {
        let mut r = Reader { bytes, at: 0 };
        let size = bytes.len();
        if r.take(MAGIC.len()).ok() != Some(&MAGIC[..]) {
            return err(format!(
                "serialized state: {size} bytes that do not start with {:?}: not an FMU state serialized by this FMU (fmi3SerializeFMUState, fmi2SerializeFMUstate)",
                String::from_utf8_lossy(MAGIC)
            ));
        }
        let version = r.u32("format version")?;
        if version != FORMAT_VERSION {
            return err(format!(
                "serialized state: format version {version}, this FMU reads version {FORMAT_VERSION}; serialize the state with this FMU"
            ));
        }
        let token_len = usize::from(r.take(1).map_err(|e| e.of("token length"))?[0]);
        let token = String::from_utf8_lossy(r.take(token_len).map_err(|e| e.of("token"))?);
        let here = self.token();
        if token != here {
            return err(format!(
                "serialized state: written by the FMU with instantiation token {token:?} (another model, parameters at export or version), this instance's is {here:?}; deserialize it into an instance of the FMU that serialized it"
            ));
        }
        let body_len = r.u64("payload length")?;
        let checksum = r.u32("checksum")?;
        let rest = (size - r.at) as u64;
        if rest != body_len {
            return err(format!(
                "serialized state: the header says {body_len} bytes of state follow it, the buffer holds {rest} ({size} bytes in all, {} expected): {}; pass the whole buffer fmi3SerializeFMUState wrote, with the size fmi3SerializedFMUStateSize gave",
                (r.at as u64).saturating_add(body_len),
                if rest < body_len {
                    "truncated"
                } else {
                    "bytes after the state"
                }
            ));
        }
        let body = &bytes[r.at..];
        let sum = crc32fast::hash(body);
        if sum != checksum {
            return err(format!(
                "serialized state: the state's CRC-32 is {sum:#010x}, the header's {checksum:#010x}: the bytes changed after serialization (corrupt); serialize the state again"
            ));
        }
        let (p, left): (Payload, &[u8]) = postcard::take_from_bytes(body).map_err(|e| {
            FmuError(format!(
                "serialized state: the state does not decode ({e}); serialize it again with this FMU"
            ))
        })?;
        if !left.is_empty() {
            return err(format!(
                "serialized state: {} bytes after the state inside its payload (the state was made otherwise than by fmi3SerializeFMUState); serialize the state again",
                left.len()
            ));
        }
        self.load_payload(p)
    }

    /// The state of a decoded payload: its values checked against this FMU's variables, its
    /// co-simulation built from its parameters and loaded with its saved state.
    fn load_payload(&self, p: Payload) -> Result<FmuState, FmuError> {
        if p.params.len() != self.params.len() {
            return err(format!(
                "serialized state: {} parameters, this FMU has {}; serialize the state with this FMU",
                p.params.len(),
                self.params.len()
            ));
        }
        let Some(actuation) = Actuation::ALL
            .into_iter()
            .find(|a| actuation_value(*a) == p.actuation)
        else {
            return err(format!(
                "serialized state: actuation = {}, not one of this FMU's levels 1 to {}",
                p.actuation,
                Actuation::ALL.len()
            ));
        };
        let Some(&(dynamics, _)) = DYNAMICS_LEVELS.iter().find(|(n, _)| *n == p.dynamics) else {
            return err(format!(
                "serialized state: {DYNAMICS} = {:?}, not one of this FMU's levels",
                p.dynamics
            ));
        };
        let sim = match p.sim {
            None => None,
            Some(state) => {
                let model = self.model_with(&p.params, dynamics)?;
                let built =
                    |e: kangaroo_sim::ModelError| FmuError(format!("serialized state: {e}"));
                Some(match (state, model.vehicle.is_some()) {
                    (SimState::Leg(state), false) => {
                        let mut sim = kangaroo_sim::CoSim::new(&model, actuation, p.start_time)
                            .map_err(built)?;
                        sim.set_state(*state).map_err(built)?;
                        Stepper::Leg(Box::new(sim))
                    }
                    (SimState::Vehicle(state), true) => {
                        let mut sim =
                            kangaroo_sim::VehicleCoSim::new(&model, p.start_time).map_err(built)?;
                        sim.set_state(*state).map_err(built)?;
                        Stepper::Vehicle(Box::new(sim))
                    }
                    (SimState::Leg(_), true) | (SimState::Vehicle(_), false) => {
                        return err(
                            "serialized state: a co-simulation of another system (the leg's or a half car's) than this FMU's; deserialize it into an instance of the FMU that serialized it",
                        );
                    }
                })
            }
        };
        Ok(FmuState {
            state: p.state,
            params: p.params,
            actuation,
            dynamics,
            road: p.road,
            commands: p.commands,
            pressures_bar: p.pressures_bar,
            start_time: p.start_time,
            sim,
        })
    }
}

/// A buffer read from the front.
struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

/// The buffer ended before a field of the header.
struct Short {
    size: usize,
}

impl Short {
    fn of(self, what: &str) -> FmuError {
        FmuError(format!(
            "serialized state: {} bytes end inside the header's {what} (truncated); pass the whole buffer fmi3SerializeFMUState wrote",
            self.size
        ))
    }
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], Short> {
        let end = self.at.checked_add(n).filter(|e| *e <= self.bytes.len());
        let Some(end) = end else {
            return Err(Short {
                size: self.bytes.len(),
            });
        };
        let s = &self.bytes[self.at..end];
        self.at = end;
        Ok(s)
    }

    fn u32(&mut self, what: &str) -> Result<u32, FmuError> {
        let b = self.take(4).map_err(|e| e.of(what))?;
        Ok(u32::from_le_bytes(b.try_into().expect("4 bytes")))
    }

    fn u64(&mut self, what: &str) -> Result<u64, FmuError> {
        let b = self.take(8).map_err(|e| e.of(what))?;
        Ok(u64::from_le_bytes(b.try_into().expect("8 bytes")))
    }
}
