//! The a priori parameters: what the estimator knows only from its aircraft
//! file or from an estimate (thesis Tables 17 and 26), and how a fractional
//! error in each is applied.
//!
//! Most are multiplicative on a group of coefficients of the aircraft file
//! (`(1 + f)` times every lift coefficient for `CL`, and so on). Three are
//! applied to the frames because the estimator takes them from the recorder
//! frame, not from its file: the mass (frames carry the operator's landing
//! mass), the thrust (the recorded net thrust stands for the thrust model or
//! its calibration) and the angle of attack and sideslip (a scale error of
//! the vanes). Positions whose nominal is zero (the CG is the reference
//! point) are perturbed as a fraction of a length that defines them: the CG's
//! longitudinal position as a fraction of its distance ahead of the main
//! gear (the nose-gear static share), its height as a fraction of its height
//! above the gear contact points.

use estimator::{Aircraft, FdrSample};
use serde::Serialize;

/// One a priori parameter of the estimator.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
pub enum Param {
    Lift,
    Drag,
    SideForce,
    RollMoment,
    PitchMoment,
    YawMoment,
    Thrust,
    Mass,
    AngleOfAttack,
    Sideslip,
    CgLongitudinal,
    CgHeight,
    Inertia,
    WingArea,
    Wheelbase,
    MainTrack,
    AeroReferencePoint,
    GroundEffectLift,
    ThrustIncidence,
}

impl Param {
    /// Every parameter the estimator takes a priori.
    pub const ALL: [Param; 19] = [
        Param::Lift,
        Param::Drag,
        Param::SideForce,
        Param::RollMoment,
        Param::PitchMoment,
        Param::YawMoment,
        Param::Thrust,
        Param::Mass,
        Param::AngleOfAttack,
        Param::Sideslip,
        Param::CgLongitudinal,
        Param::CgHeight,
        Param::Inertia,
        Param::WingArea,
        Param::Wheelbase,
        Param::MainTrack,
        Param::AeroReferencePoint,
        Param::GroundEffectLift,
        Param::ThrustIncidence,
    ];

    /// Short name (tables, plots, the command line).
    pub fn name(self) -> &'static str {
        match self {
            Param::Lift => "CL",
            Param::Drag => "CD",
            Param::SideForce => "CY",
            Param::RollMoment => "Cl",
            Param::PitchMoment => "Cm",
            Param::YawMoment => "Cn",
            Param::Thrust => "thrust",
            Param::Mass => "mass",
            Param::AngleOfAttack => "alpha",
            Param::Sideslip => "beta",
            Param::CgLongitudinal => "cg_x",
            Param::CgHeight => "cg_height",
            Param::Inertia => "inertia",
            Param::WingArea => "wing_area",
            Param::Wheelbase => "wheelbase",
            Param::MainTrack => "main_track",
            Param::AeroReferencePoint => "aero_ref",
            Param::GroundEffectLift => "ground_effect",
            Param::ThrustIncidence => "thrust_incidence",
        }
    }

    /// What a fraction `f` does.
    pub fn description(self) -> &'static str {
        match self {
            Param::Lift => {
                "every lift coefficient (cl0, cl_alpha, flap, spoiler, q, elevator, stabiliser) x (1+f)"
            }
            Param::Drag => {
                "every drag coefficient (cd0, gear, flap, spoiler, induced, alpha, beta terms) x (1+f)"
            }
            Param::SideForce => "cy_beta x (1+f)",
            Param::RollMoment => "rolling-moment derivatives x (1+f)",
            Param::PitchMoment => "pitching-moment coefficients x (1+f)",
            Param::YawMoment => "yawing-moment derivatives x (1+f)",
            Param::Thrust => "recorded net thrust x (1+f) (thrust model / calibration)",
            Param::Mass => "landing mass x (1+f) (frames and file)",
            Param::AngleOfAttack => "recorded angle of attack x (1+f)",
            Param::Sideslip => "recorded sideslip x (1+f)",
            Param::CgLongitudinal => "CG moved forward by f x its distance ahead of the main gear",
            Param::CgHeight => "CG raised by f x its height above the gear contact points",
            Param::Inertia => "every inertia (Ixx, Iyy, Izz, Ixz) x (1+f)",
            Param::WingArea => "reference wing area x (1+f) (every aerodynamic force and moment)",
            Param::Wheelbase => "nose gear's distance ahead of the mains x (1+f)",
            Param::MainTrack => "main-gear track x (1+f)",
            Param::AeroReferencePoint => "aerodynamic reference point's offset from the CG x (1+f)",
            Param::GroundEffectLift => "ground-effect lift increase x (1+f)",
            Param::ThrustIncidence => "thrust-line incidence x (1+f)",
        }
    }

    /// Parse a short name.
    pub fn from_name(name: &str) -> Option<Param> {
        Self::ALL.iter().copied().find(|p| p.name() == name)
    }

    /// Apply a fractional error `f` (0.1 = +10 %) to the estimator's
    /// aircraft file and to the frames it is given.
    pub fn apply(self, f: f64, aircraft: &mut Aircraft, frames: &mut [FdrSample]) {
        let k = 1.0 + f;
        let a = &mut aircraft.aero;
        let main_x = 0.5 * (aircraft.gear.left.contact_m[0] + aircraft.gear.right.contact_m[0]);
        let main_z = 0.5 * (aircraft.gear.left.contact_m[2] + aircraft.gear.right.contact_m[2]);
        match self {
            Param::Lift => a.scale_lift(k),
            Param::Drag => {
                a.scale_parasite_drag(k);
                a.cd_spoiler *= k;
                a.cd_induced_k *= k;
            }
            Param::SideForce => a.cy_beta_per_rad *= k,
            Param::RollMoment => {
                for c in [&mut a.cl_roll_beta_per_rad, &mut a.cl_roll_p, &mut a.cl_roll_r] {
                    *c *= k;
                }
            }
            Param::PitchMoment => {
                for c in [
                    &mut a.cm0,
                    &mut a.cm_alpha_per_rad,
                    &mut a.cm_flap_per_rad,
                    &mut a.cm_spoiler,
                    &mut a.cm_q,
                    &mut a.cm_elevator_per_rad,
                    &mut a.cm_stabiliser_per_rad,
                ] {
                    *c *= k;
                }
            }
            Param::YawMoment => {
                for c in [&mut a.cn_beta_per_rad, &mut a.cn_p, &mut a.cn_r] {
                    *c *= k;
                }
            }
            Param::Thrust => frames
                .iter_mut()
                .for_each(|s| s.net_thrust_n.iter_mut().for_each(|t| *t *= k)),
            Param::Mass => {
                aircraft.mass.mass_kg *= k;
                frames.iter_mut().for_each(|s| s.mass_kg *= k);
            }
            Param::AngleOfAttack => frames.iter_mut().for_each(|s| s.alpha_rad *= k),
            Param::Sideslip => frames.iter_mut().for_each(|s| s.beta_rad *= k),
            Param::CgLongitudinal => {
                let cg = &mut aircraft.mass.cg_m;
                cg[0] += f * (cg[0] - main_x);
            }
            Param::CgHeight => {
                let cg = &mut aircraft.mass.cg_m;
                cg[2] -= f * (main_z - cg[2]);
            }
            Param::Inertia => {
                let m = &mut aircraft.mass;
                for c in [
                    &mut m.ixx_kg_m2,
                    &mut m.iyy_kg_m2,
                    &mut m.izz_kg_m2,
                    &mut m.ixz_kg_m2,
                ] {
                    *c *= k;
                }
            }
            Param::WingArea => aircraft.geometry.wing_area_m2 *= k,
            Param::Wheelbase => {
                let n = &mut aircraft.gear.nose.contact_m[0];
                *n = main_x + (*n - main_x) * k;
            }
            Param::MainTrack => {
                aircraft.gear.left.contact_m[1] *= k;
                aircraft.gear.right.contact_m[1] *= k;
            }
            Param::AeroReferencePoint => {
                let cg = aircraft.mass.cg_m;
                let r = &mut aircraft.geometry.aero_reference_point_m;
                for i in 0..3 {
                    r[i] = cg[i] + (r[i] - cg[i]) * k;
                }
            }
            Param::GroundEffectLift => a.ground_effect.lift_increase *= k,
            Param::ThrustIncidence => aircraft.engines.iter_mut().for_each(|e| e.incidence_rad *= k),
        }
    }
}

/// The aircraft file and frames with every `(parameter, fraction)` applied.
pub fn perturbed(
    aircraft: &Aircraft,
    frames: &[FdrSample],
    errors: &[(Param, f64)],
) -> (Aircraft, Vec<FdrSample>) {
    let mut a = aircraft.clone();
    let mut fr = frames.to_vec();
    for (p, f) in errors {
        p.apply(*f, &mut a, &mut fr);
    }
    (a, fr)
}
