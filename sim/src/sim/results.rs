//! What a run records: the link's, the wind's, the steering's and the faults' counters, and the
//! time series.

/// What the link did over a run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct LinkStats {
    /// Messages sent (one per neighbour per broadcast).
    pub sent: u64,
    /// Lost at random.
    pub lost: u64,
    /// Dropped because a radio was off (blackout).
    pub blacked_out: u64,
    /// Delivered to the library (`receive_phase_gated` accepted).
    pub delivered: u64,
    /// Kept out by the library's phase gate (`Error::PhaseGated`: the phase contradicted the
    /// prediction from the neighbour's previous record by more than `gains.phase_gate_deg`).
    pub gated: u64,
}

/// What the wind-aware ticks did over a run (`[wind_aware]`).
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct WindStats {
    /// Aircraft-ticks flown on the wind-aware tick (`State::step_wind`).
    pub wind_ticks: u64,
    /// Winds the library refused (`State::set_wind`; the previous one stays).
    pub refused_winds: u64,
    /// Aircraft-ticks flown on the plain tick (`State::step`): all of them with `mode = "off"`,
    /// those before the estimate is ready with `onboard`.
    pub plain_ticks: u64,
    /// For each aircraft, when its on-board estimate first was ready; `null` if never (or not
    /// `onboard`) `[s]`.
    pub estimate_ready_s: Vec<Option<f64>>,
    /// RMS of `|estimated - true wind|` over the ticks flown on the estimate `[m/s]`; `null`
    /// without them.
    pub estimate_error_rms_mps: Option<f64>,
    /// Largest `|estimated - true wind|` over those ticks `[m/s]`.
    pub estimate_error_max_mps: Option<f64>,
    /// RMS of the estimated minus the true airspeed over those ticks `[m/s]`.
    pub airspeed_error_rms_mps: Option<f64>,
}

/// What the rovers' steering did over a run, tick by tick (`[vehicle] kind = "rover"`).
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct SteeringStats {
    /// For each rover, the accepted ticks that computed a new steering command.
    pub commands: Vec<u64>,
    /// For each rover, those whose command exceeded `+-MAX_DELTA` and was bounded.
    pub clamped: Vec<u64>,
    /// For each rover, the largest `|delta|` commanded, before the bound `[rad]`.
    pub max_demand_rad: Vec<f64>,
    /// For each rover, when it was commanded `[s]`.
    pub max_demand_time_s: Vec<f64>,
    /// For each rover, its largest turn rate `|v tan(delta) / L|` over the run `[rad/s]`.
    pub max_turn_rate_rad_s: Vec<f64>,
}

/// What the injected faults did over a run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct FaultStats {
    /// Messages queued a second time (`faults.duplicate`).
    pub duplicated: u64,
    /// Messages held back (`faults.late`).
    pub late: u64,
    /// `DCF_REG_TABLE` messages sent (each to every aircraft, as a broadcast uplink).
    pub reg_table_sent: u64,
    /// `DCF_REG_TABLE` messages refused by the aircraft they address, or not ignored by the others.
    pub reg_table_refused: u64,
    /// Ticks fed a glitched GPS position.
    pub glitch_ticks: u64,
    /// Phases broadcast from a glitched tick.
    pub glitched_broadcasts: u64,
    /// Ticks fed a NaN position.
    pub nan_ticks: u64,
}

/// The recorded time series, sample-major.
#[derive(Clone, Debug, Default)]
pub struct Trace {
    /// Number of aircraft.
    pub aircraft: usize,
    /// Number of edges.
    pub edges: usize,
    /// Sample times `[s]`.
    pub t: Vec<f64>,
    /// True east position, `aircraft` per sample `[m]`.
    pub east: Vec<f64>,
    /// True north position `[m]`.
    pub north: Vec<f64>,
    /// Radius command `[m]`.
    pub radius_command: Vec<f64>,
    /// Roll `[rad]`.
    pub roll: Vec<f64>,
    /// A rover's steering command before `BoundDelta`, `aircraft` per sample; empty for aircraft
    /// `[rad]`.
    pub steering_demand: Vec<f64>,
    /// A rover's steering angle (the wheels), `aircraft` per sample; empty for aircraft `[rad]`.
    pub steering: Vec<f64>,
    /// True edge errors `e_k = wrap(wrap(theta_tail - theta_head) - s angle_k)`, `edges` per sample,
    /// in the phase the aircraft's law holds (the polar angle, the wind-aware law's too: the
    /// library's `WindCircleFamily`), from the true positions `[deg]`.
    pub edge_error_deg: Vec<f64>,
    /// The same errors in polar angles, whatever the law (equal to `edge_error_deg` unless
    /// wind-aware) `[deg]`.
    pub polar_error_deg: Vec<f64>,
    /// The same error as the edge's tail computes it on board (GPS positions, received phases); NaN
    /// while the head's phase is stale `[deg]`.
    pub onboard_error_deg: Vec<f64>,
    /// Neighbours with a fresh phase at the last accepted tick, `aircraft` per sample: 0 means
    /// every neighbour's phase is older than `gains.timeout_ms`, and the aircraft flies `r` (u = 0).
    pub fresh_neighbors: Vec<u8>,
}

impl Trace {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// `true` without samples.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// Edge errors of sample `i`.
    pub fn errors(&self, i: usize) -> &[f64] {
        &self.edge_error_deg[i * self.edges..(i + 1) * self.edges]
    }

    /// Polar-angle edge errors of sample `i`.
    pub fn polar_errors(&self, i: usize) -> &[f64] {
        &self.polar_error_deg[i * self.edges..(i + 1) * self.edges]
    }

    /// On-board edge errors of sample `i` (NaN where stale).
    pub fn onboard_errors(&self, i: usize) -> &[f64] {
        &self.onboard_error_deg[i * self.edges..(i + 1) * self.edges]
    }

    /// Euclidean norm of the edge errors of sample `i` `[deg]`.
    pub fn error_norm(&self, i: usize) -> f64 {
        self.errors(i).iter().map(|e| e * e).sum::<f64>().sqrt()
    }
}

/// The result of a run.
#[derive(Clone, Debug, Default)]
pub struct RunResult {
    /// The time series (empty when recording was off).
    pub trace: Trace,
    /// Navigation ticks simulated (per aircraft).
    pub ticks: u64,
    /// Link counters.
    pub link: LinkStats,
    /// Ticks where `State::step` refused (the aircraft kept its previous command).
    pub step_errors: u64,
    /// Ticks where the tracker returned its degenerate safe command.
    pub degenerate_ticks: u64,
    /// Accepted ticks (OK or degenerate) whose output held a NaN or infinity anywhere (roll set
    /// point, GVF telemetry, radius command, `u`, phase, neighbour errors); must stay 0. Such an
    /// output is not flown (the previous command is kept).
    pub nonfinite_outputs: u64,
    /// Fault counters.
    pub faults: FaultStats,
    /// Wind-aware counters.
    pub wind: WindStats,
    /// The rovers' steering; `None` for aircraft.
    pub steering: Option<SteeringStats>,
}
