//! The experiment kinds a scenario can name, built from their tables: the fixed-axle rig
//! (`ringtire_tire::Rig`) and the full vehicle (`ringtire_vehicle::Vehicle`), each adapted
//! to [`crate::Experiment`]; each wheel sees the road through a
//! [`RoadContact`] (3D tandem elliptical cams, or a single point).

mod rig;
mod vehicle;

use ringtire_mf::MagicFormula;
use ringtire_road::{AnyRoad, RoadConfig};
use ringtire_tire::envelope::{EnvelopeError, EnvelopeParams, RoadContact};
use ringtire_tire::modes::ModalFilter;
use ringtire_tire::{MfRelaxed, MfSteady, RigConfig, RigidRing, RingOverrides, Tire};

use crate::error::SimError;
use crate::pipeline::{RoadChoice, Setup};
use crate::scenario::{Kind, Scenario, TireModel, TireSection};

/// Build the experiment of `scenario`'s kind on `road`.
pub fn build(scenario: &Scenario, road: RoadChoice) -> Result<Setup, SimError> {
    let tire_section: TireSection = scenario
        .tire
        .clone()
        .ok_or_else(|| scenario.invalid("tire", "a [tire] table is required"))?;
    let tir = scenario.resolve(&tire_section.tir);
    let mf =
        MagicFormula::from_file(&tir).map_err(|e| scenario.invalid("tire.tir", e.to_string()))?;
    let road = build_road(scenario, road)?;
    let mut warnings: Vec<String> = mf.warnings().iter().map(|w| format!("tire: {w}")).collect();
    let contact = road_contact(&mf, tire_section.enveloping)
        .map_err(|e| scenario.invalid("tire.tir", format!("enveloping parameters: {e}")))?;
    if let Some(env) = contact.enveloper() {
        let max_step = env.params().max_step;
        if let Some(h) = road.largest_obstacle().filter(|&h| h > max_step) {
            // The cams search the road only as far as their contour rises by max_step.
            warnings.push(format!(
                "road: an obstacle {h} m high (or deep) exceeds the .tir's ELLIPS_MAX_STEP \
                 = {max_step} m, the largest step the tandem cams reach over; the effective \
                 road plane jumps where the cams first find it"
            ));
        }
    }
    if tire_section.modal_coordinates
        && (tire_section.model != TireModel::RigidRing || scenario.scenario.kind != Kind::Rig)
    {
        return Err(scenario.invalid(
            "tire.modal_coordinates",
            "needs model = \"rigid_ring\" on kind = \"rig\"",
        ));
    }
    let steady = MfSteady::new(mf.clone());
    match tire_section.model {
        TireModel::MfSteady => dispatch(
            scenario,
            MfSteady::new(mf),
            steady,
            road,
            contact,
            None,
            &mut warnings,
        ),
        TireModel::MfRelaxed => dispatch(
            scenario,
            MfRelaxed::new(mf),
            steady,
            road,
            contact,
            None,
            &mut warnings,
        ),
        TireModel::RigidRing => {
            let overrides = match &tire_section.ring {
                Some(p) => RingOverrides::from_file(&scenario.resolve(p))
                    .map_err(|e| scenario.invalid("tire.ring", e.to_string()))?,
                None => RingOverrides::default(),
            };
            let ring = RigidRing::new(mf, &overrides)
                .map_err(|e| scenario.invalid("tire", e.to_string()))?;
            warnings.extend(ring.warnings().iter().map(|w| format!("tire: {w}")));
            let modal = if tire_section.modal_coordinates {
                let config: RigConfig = scenario.required_table("rig")?;
                // the rig's own errors name the rig, not the modal filter built on it
                config
                    .validate()
                    .map_err(|e| scenario.invalid("rig", e.to_string()))?;
                let filter = ModalFilter::at_start(ring.clone(), &config)
                    .map_err(|e| scenario.invalid("tire.modal_coordinates", e.to_string()))?;
                Some(filter)
            } else {
                None
            };
            dispatch(scenario, ring, steady, road, contact, modal, &mut warnings)
        }
    }
}

/// Build the kind's experiment with tire model `T` (and the rig's modal channels;
/// `steady`, the steady-state MF of the same .tir, for the vehicle driver's model).
fn dispatch<T: Tire + Clone + 'static>(
    scenario: &Scenario,
    tire: T,
    steady: MfSteady,
    road: AnyRoad,
    contact: RoadContact,
    modal: Option<ModalFilter>,
    warnings: &mut Vec<String>,
) -> Result<Setup, SimError> {
    let warnings = std::mem::take(warnings);
    match scenario.scenario.kind {
        Kind::Rig => rig::build(scenario, tire, road, contact, modal, warnings),
        Kind::Vehicle => vehicle::build(scenario, tire, steady, road, contact, warnings),
    }
}

/// The scenario's `[road]` (flat if absent), or a flat road for the smooth baseline.
fn build_road(scenario: &Scenario, choice: RoadChoice) -> Result<AnyRoad, SimError> {
    let flat = || RoadConfig::Flat {
        height_m: 0.0,
        friction: 1.0,
    };
    let config = match choice {
        RoadChoice::Smooth => flat(),
        RoadChoice::AsWritten => scenario.table::<RoadConfig>("road")?.unwrap_or_else(flat),
    };
    config
        .build(scenario.dir())
        .map_err(|e| scenario.invalid("road", e.to_string()))
}

/// The contact of a tire of `mf`'s property file: cams from its `[CONTACT_PATCH]` section
/// when `enveloping`, else a single point. The cam rows start at the contact half-width at
/// the nominal load (the enveloper moves them when the tire reports another width).
fn road_contact(mf: &MagicFormula, enveloping: bool) -> Result<RoadContact, EnvelopeError> {
    if !enveloping {
        return Ok(RoadContact::SinglePoint);
    }
    let c = &mf.params().c;
    let (_, b) = mf.contact_patch(c.vertical.fnomin, c.operating_conditions.inflpres);
    let b = if b.is_finite() && b > 0.0 {
        b
    } else {
        0.5 * c.dimension.width
    };
    RoadContact::enveloping(EnvelopeParams::from_tir(mf.params())?, b)
}
