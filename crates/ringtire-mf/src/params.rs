//! Every property-file value in SI, grouped by section, with the defaults MFeval
//! (`readTIR.m`, Marco Furlan) gives to keys a file leaves out. Field names are the
//! .tir keys in lower case (`[INERTIA] MASS` is `inertia.mass`).
//!
//! Keys are scoped by section. A known key found in another section is still taken (as
//! MFeval does, which ignores sections), with a warning; unknown sections and keys are
//! kept in [`MfParams::extra`] with a warning.

use crate::error::{TirError, TirWarning};
use crate::tir::{Document, Entry, RawValue, Table};
use crate::units::{Dim, UnitSystem};

/// Declares the section structs, their defaults, their key tables and [`MfParams`].
macro_rules! tir_sections {
    ($( $ty:ident $name:ident, $sect:literal, $doc:literal {
        $( $field:ident : $key:literal = $default:expr, $dim:ident, $fdoc:literal; )*
    } )*) => {
        $(
            #[doc = $doc]
            #[derive(Debug, Clone, PartialEq)]
            pub struct $ty {
                $( #[doc = $fdoc] pub $field: f64, )*
            }

            impl Default for $ty {
                fn default() -> Self {
                    Self { $( $field: $default, )* }
                }
            }

            impl $ty {
                /// The section's keys and the kind of each value.
                pub const KEYS: &'static [(&'static str, Dim)] = &[ $( ($key, Dim::$dim), )* ];

                /// The value of `key` in SI, if the section has it.
                pub fn get(&self, key: &str) -> Option<f64> {
                    match key {
                        $( $key => Some(self.$field), )*
                        _ => None,
                    }
                }

                fn set(&mut self, key: &str, value: f64) -> bool {
                    match key {
                        $( $key => { self.$field = value; true } )*
                        _ => false,
                    }
                }
            }
        )*

        /// All numeric property-file values in SI, by section.
        #[derive(Debug, Clone, PartialEq, Default)]
        pub struct Coefficients {
            $( #[doc = $doc] pub $name: $ty, )*
        }

        impl Coefficients {
            /// The section names in file order, with their key tables.
            pub const SECTIONS: &'static [(&'static str, &'static [(&'static str, Dim)])] =
                &[ $( ($sect, $ty::KEYS), )* ];

            /// The value of `[section] key` in SI.
            pub fn get(&self, section: &str, key: &str) -> Option<f64> {
                match section {
                    $( $sect => self.$name.get(key), )*
                    _ => None,
                }
            }

            fn set(&mut self, section: &str, key: &str, value: f64) -> bool {
                match section {
                    $( $sect => self.$name.set(key, value), )*
                    _ => false,
                }
            }
        }
    };
}

tir_sections! {
    Model model, "MODEL", "`[MODEL]`: model switches and reference speeds." {
        fittyp: "FITTYP" = 0.0, None, "Magic Formula version number (6/21 = MF 5.2, 61 = MF 6.1, 62 = MF 6.2) [-]";
        longvl: "LONGVL" = 16.7, Speed, "Nominal speed [m/s]";
        vxlow: "VXLOW" = 1.0, Speed, "Lower boundary of slip calculation [m/s]";
        road_increment: "ROAD_INCREMENT" = 0.01, Length, "Increment in road sampling [m]";
        road_direction: "ROAD_DIRECTION" = 1.0, None, "Direction of travelled distance [-]";
        user_sub_id: "USER_SUB_ID" = 815.0, None, "Adams user subroutine id (kept, unused) [-]";
        n_tire_states: "N_TIRE_STATES" = 4.0, None, "Adams number of tyre states (kept, unused) [-]";
        use_mode: "USE_MODE" = 124.0, None, "Adams tyre use mode switch (kept, unused: see `MfOptions`) [-]";
        hmax_local: "HMAX_LOCAL" = 2.5e-4, Time, "Adams local integration time step (kept, unused) [s]";
        time_switch_integ: "TIME_SWITCH_INTEG" = 0.1, Time, "Adams integrator switch time (kept, unused) [s]";
        switch_integ: "SWITCH_INTEG" = 0.0, None, "Adams integrator switch (kept, unused) [-]";
    }
    Dimension dimension, "DIMENSION", "`[DIMENSION]`: tyre and rim geometry." {
        unloaded_radius: "UNLOADED_RADIUS" = 0.3135, Length, "Free tyre radius [m]";
        width: "WIDTH" = 0.205, Length, "Nominal section width of the tyre [m]";
        aspect_ratio: "ASPECT_RATIO" = 0.6, None, "Nominal aspect ratio [-]";
        rim_radius: "RIM_RADIUS" = 0.1905, Length, "Nominal rim radius [m]";
        rim_width: "RIM_WIDTH" = 0.152, Length, "Rim width [m]";
    }
    OperatingConditions operating_conditions, "OPERATING_CONDITIONS", "`[OPERATING_CONDITIONS]`: pressures." {
        inflpres: "INFLPRES" = 220000.0, Pressure, "Tyre inflation pressure [Pa]";
        nompres: "NOMPRES" = 220000.0, Pressure, "Nominal tyre inflation pressure [Pa]";
    }
    Inertia inertia, "INERTIA", "`[INERTIA]`: tyre and belt mass and inertia." {
        mass: "MASS" = 9.3, Mass, "Tyre mass [kg]";
        ixx: "IXX" = 0.391, Inertia, "Tyre diametral moment of inertia [kg m²]";
        iyy: "IYY" = 0.736, Inertia, "Tyre polar moment of inertia [kg m²]";
        belt_mass: "BELT_MASS" = 7.0, Mass, "Belt mass [kg]";
        belt_ixx: "BELT_IXX" = 0.34, Inertia, "Belt diametral moment of inertia [kg m²]";
        belt_iyy: "BELT_IYY" = 0.6, Inertia, "Belt polar moment of inertia [kg m²]";
        gravity: "GRAVITY" = -9.81, Acceleration, "Gravity acting on belt in z direction [m/s²]";
    }
    Vertical vertical, "VERTICAL", "`[VERTICAL]`: load, vertical stiffness, radii and bottoming." {
        fnomin: "FNOMIN" = 4000.0, Force, "Nominal wheel load [N]";
        vertical_stiffness: "VERTICAL_STIFFNESS" = 200000.0, Stiffness, "Tyre vertical stiffness [N/m]";
        vertical_damping: "VERTICAL_DAMPING" = 50.0, Damping, "Tyre vertical damping [N s/m]";
        mc_contour_a: "MC_CONTOUR_A" = 0.5, None, "Motorcycle contour ellips A [-]";
        mc_contour_b: "MC_CONTOUR_B" = 0.5, None, "Motorcycle contour ellips B [-]";
        breff: "BREFF" = 8.4, None, "Low load stiffness effective rolling radius [-]";
        dreff: "DREFF" = 0.27, None, "Peak value of effective rolling radius [-]";
        freff: "FREFF" = 0.07, None, "High load stiffness effective rolling radius [-]";
        q_re0: "Q_RE0" = 1.0, None, "Ratio of free tyre radius with nominal tyre radius [-]";
        q_v1: "Q_V1" = 0.0, None, "Tyre radius increase with speed [-]";
        q_v2: "Q_V2" = 0.0, None, "Vertical stiffness increase with speed [-]";
        q_fz1: "Q_FZ1" = 0.0, None, "Linear term in load vs. deflection (derived from VERTICAL_STIFFNESS when absent, as MFeval does always) [-]";
        q_fz2: "Q_FZ2" = 1.0e-4, None, "Quadratic term in load vs. deflection [-]";
        q_fcx: "Q_FCX" = 0.0, None, "Longitudinal force influence on vertical stiffness [-]";
        q_fcy: "Q_FCY" = 0.0, None, "Lateral force influence on vertical stiffness [-]";
        q_cam: "Q_CAM" = 0.0, None, "Stiffness reduction due to camber [-]";
        pfz1: "PFZ1" = 0.0, None, "Pressure effect on vertical stiffness [-]";
        bottom_offst: "BOTTOM_OFFST" = 0.01, Length, "Distance to rim when bottoming starts to occur [m]";
        bottom_stiff: "BOTTOM_STIFF" = 2000000.0, Stiffness, "Vertical stiffness of bottomed tyre [N/m]";
        q_fcy2: "Q_FCY2" = 0.0, None, "Explicit load dependency for including the lateral force influence on vertical stiffness [-]";
        q_cam1: "Q_CAM1" = 0.0, PerLength, "Linear load dependent camber angle influence on vertical stiffness [1/m]";
        q_cam2: "Q_CAM2" = 0.0, PerLengthSquared, "Quadratic load dependent camber angle influence on vertical stiffness [1/m²]";
        q_cam3: "Q_CAM3" = 0.0, None, "Linear load and camber angle dependent reduction on vertical stiffness [-]";
        q_fys1: "Q_FYS1" = 0.0, Force, "Combined camber angle and side slip angle effect on vertical stiffness (constant) [N]";
        q_fys2: "Q_FYS2" = 0.0, Force, "Combined camber angle and side slip angle linear effect on vertical stiffness [N]";
        q_fys3: "Q_FYS3" = 0.0, Force, "Combined camber angle and side slip angle quadratic effect on vertical stiffness [N]";
        q_a1: "Q_A1" = 0.0, None, "MF 5.2 square root load term in contact length [-]";
        q_a2: "Q_A2" = 0.0, None, "MF 5.2 linear load term in contact length [-]";
    }
    Structural structural, "STRUCTURAL", "`[STRUCTURAL]`: carcass stiffnesses, ring modes and damping (MF-Swift)." {
        longitudinal_stiffness: "LONGITUDINAL_STIFFNESS" = 300000.0, Stiffness, "Tyre overall longitudinal stiffness [N/m]";
        lateral_stiffness: "LATERAL_STIFFNESS" = 100000.0, Stiffness, "Tyre overall lateral stiffness [N/m]";
        yaw_stiffness: "YAW_STIFFNESS" = 5000.0, Moment, "Tyre overall yaw stiffness [N m/rad]";
        freq_long: "FREQ_LONG" = 80.0, Frequency, "Undamped frequency fore/aft and vertical mode [Hz]";
        freq_lat: "FREQ_LAT" = 40.0, Frequency, "Undamped frequency lateral mode [Hz]";
        freq_yaw: "FREQ_YAW" = 50.0, Frequency, "Undamped frequency yaw and camber mode [Hz]";
        freq_windup: "FREQ_WINDUP" = 70.0, Frequency, "Undamped frequency wind-up mode [Hz]";
        damp_long: "DAMP_LONG" = 0.04, None, "Dimensionless damping fore/aft and vertical mode [-]";
        damp_lat: "DAMP_LAT" = 0.04, None, "Dimensionless damping lateral mode [-]";
        damp_yaw: "DAMP_YAW" = 0.04, None, "Dimensionless damping yaw and camber mode [-]";
        damp_windup: "DAMP_WINDUP" = 0.04, None, "Dimensionless damping wind-up mode [-]";
        damp_residual: "DAMP_RESIDUAL" = 0.0020, None, "Residual damping (proportional to stiffness) [-]";
        damp_vlow: "DAMP_VLOW" = 0.0010, None, "Additional low speed damping (proportional to stiffness) [-]";
        q_bvx: "Q_BVX" = 0.0, None, "Load and speed influence on in-plane translation stiffness [-]";
        q_bvt: "Q_BVT" = 0.0, None, "Load and speed influence on in-plane rotation stiffness [-]";
        pcfx1: "PCFX1" = 0.0, None, "Tyre overall longitudinal stiffness vertical deflection dependency linear term [-]";
        pcfx2: "PCFX2" = 0.0, None, "Tyre overall longitudinal stiffness vertical deflection dependency quadratic term [-]";
        pcfx3: "PCFX3" = 0.0, None, "Tyre overall longitudinal stiffness pressure dependency [-]";
        pcfy1: "PCFY1" = 0.0, None, "Tyre overall lateral stiffness vertical deflection dependency linear term [-]";
        pcfy2: "PCFY2" = 0.0, None, "Tyre overall lateral stiffness vertical deflection dependency quadratic term [-]";
        pcfy3: "PCFY3" = 0.0, None, "Tyre overall lateral stiffness pressure dependency [-]";
        pcmz1: "PCMZ1" = 0.0, None, "Tyre overall yaw stiffness pressure dependency [-]";
    }
    ContactPatch contact_patch, "CONTACT_PATCH", "`[CONTACT_PATCH]`: contact size and enveloping ellipsoids." {
        q_ra1: "Q_RA1" = 0.5, None, "Square root term in contact length equation [-]";
        q_ra2: "Q_RA2" = 1.0, None, "Linear term in contact length equation [-]";
        q_rb1: "Q_RB1" = 1.0, None, "Root term in contact width equation [-]";
        q_rb2: "Q_RB2" = -1.0, None, "Linear term in contact width equation [-]";
        ellips_shift: "ELLIPS_SHIFT" = 0.8, None, "Scaling of distance between front and rear ellipsoid [-]";
        ellips_length: "ELLIPS_LENGTH" = 1.0, None, "Semi major axis of ellipsoid [-]";
        ellips_height: "ELLIPS_HEIGHT" = 1.0, None, "Semi minor axis of ellipsoid [-]";
        ellips_order: "ELLIPS_ORDER" = 1.8, None, "Order of ellipsoid [-]";
        ellips_max_step: "ELLIPS_MAX_STEP" = 0.025, Length, "Maximum height of road step [m]";
        ellips_nwidth: "ELLIPS_NWIDTH" = 10.0, None, "Number of parallel ellipsoids [-]";
        ellips_nlength: "ELLIPS_NLENGTH" = 10.0, None, "Number of ellipsoids at sides of contact patch [-]";
        env_c1: "ENV_C1" = 0.0, None, "Effective height attenuation [-]";
        env_c2: "ENV_C2" = 0.0, None, "Effective plane angle attenuation [-]";
    }
    PressureRange pressure_range, "INFLATION_PRESSURE_RANGE", "`[INFLATION_PRESSURE_RANGE]`: valid pressures." {
        presmin: "PRESMIN" = 10000.0, Pressure, "Minimum valid tyre inflation pressure [Pa]";
        presmax: "PRESMAX" = 1000000.0, Pressure, "Minimum valid tyre inflation pressure [Pa]";
    }
    LoadRange load_range, "VERTICAL_FORCE_RANGE", "`[VERTICAL_FORCE_RANGE]`: valid loads." {
        fzmin: "FZMIN" = 100.0, Force, "Minimum allowed wheel load [N]";
        fzmax: "FZMAX" = 10000.0, Force, "Maximum allowed wheel load [N]";
    }
    LongSlipRange long_slip_range, "LONG_SLIP_RANGE", "`[LONG_SLIP_RANGE]`: valid longitudinal slip." {
        kpumin: "KPUMIN" = -1.5, None, "Minimum valid wheel slip [-]";
        kpumax: "KPUMAX" = 1.5, None, "Maximum valid wheel slip [-]";
    }
    SlipAngleRange slip_angle_range, "SLIP_ANGLE_RANGE", "`[SLIP_ANGLE_RANGE]`: valid slip angles." {
        alpmin: "ALPMIN" = -1.5, Angle, "Minimum valid slip angle [rad]";
        alpmax: "ALPMAX" = 1.5, Angle, "Maximum valid slip angle [rad]";
    }
    InclinationRange inclination_range, "INCLINATION_ANGLE_RANGE", "`[INCLINATION_ANGLE_RANGE]`: valid inclination angles." {
        cammin: "CAMMIN" = -0.175, Angle, "Minimum valid camber angle [rad]";
        cammax: "CAMMAX" = 0.175, Angle, "Maximum valid camber angle [rad]";
    }
    Scaling scaling, "SCALING_COEFFICIENTS", "`[SCALING_COEFFICIENTS]`: the user scaling factors λ." {
        lfzo: "LFZO" = 1.0, None, "Scale factor of nominal (rated) load [-]";
        lcx: "LCX" = 1.0, None, "Scale factor of Fx shape factor [-]";
        lmux: "LMUX" = 1.0, None, "Scale factor of Fx peak friction coefficient [-]";
        lex: "LEX" = 1.0, None, "Scale factor of Fx curvature factor [-]";
        lkx: "LKX" = 1.0, None, "Scale factor of Fx slip stiffness [-]";
        lhx: "LHX" = 1.0, None, "Scale factor of Fx horizontal shift [-]";
        lvx: "LVX" = 1.0, None, "Scale factor of Fx vertical shift [-]";
        lcy: "LCY" = 1.0, None, "Scale factor of Fy shape factor [-]";
        lmuy: "LMUY" = 1.0, None, "Scale factor of Fy peak friction coefficient [-]";
        ley: "LEY" = 1.0, None, "Scale factor of Fy curvature factor [-]";
        lky: "LKY" = 1.0, None, "Scale factor of Fy cornering stiffness [-]";
        lhy: "LHY" = 1.0, None, "Scale factor of Fy horizontal shift [-]";
        lvy: "LVY" = 1.0, None, "Scale factor of Fy vertical shift [-]";
        ltr: "LTR" = 1.0, None, "Scale factor of Peak of pneumatic trail [-]";
        lres: "LRES" = 1.0, None, "Scale factor for offset of Mz residual torque [-]";
        lxal: "LXAL" = 1.0, None, "Scale factor of alpha influence on Fx [-]";
        lyka: "LYKA" = 1.0, None, "Scale factor of kappa influence on Fy [-]";
        lvyka: "LVYKA" = 1.0, None, "Scale factor of kappa induced Fy [-]";
        ls: "LS" = 1.0, None, "Scale factor of Moment arm of Fx [-]";
        lkyc: "LKYC" = 1.0, None, "Scale factor of Fy camber stiffness [-]";
        lkzc: "LKZC" = 1.0, None, "Scale factor of Mz camber stiffness [-]";
        lvmx: "LVMX" = 1.0, None, "Scale factor of Mx vertical shift [-]";
        lmx: "LMX" = 1.0, None, "Scale factor of Mx overturning moment [-]";
        lmy: "LMY" = 1.0, None, "Scale factor of rolling resistance torque [-]";
        lmp: "LMP" = 1.0, None, "Scale factor of Mz parking torque [-]";
        lsgkp: "LSGKP" = 1.0, None, "Scale factor of relaxation length of Fx (MF 5.2) [-]";
        lsgal: "LSGAL" = 1.0, None, "Scale factor of relaxation length of Fy (MF 5.2) [-]";
    }
    Longitudinal longitudinal, "LONGITUDINAL_COEFFICIENTS", "`[LONGITUDINAL_COEFFICIENTS]`: Fx coefficients." {
        pcx1: "PCX1" = 1.65, None, "Shape factor Cfx for longitudinal force [-]";
        pdx1: "PDX1" = 1.3, None, "Longitudinal friction Mux at Fznom [-]";
        pdx2: "PDX2" = -0.15, None, "Variation of friction Mux with load [-]";
        pdx3: "PDX3" = 0.0, None, "Variation of friction Mux with camber [-]";
        pex1: "PEX1" = 0.0, None, "Longitudinal curvature Efx at Fznom [-]";
        pex2: "PEX2" = 0.0, None, "Variation of curvature Efx with load [-]";
        pex3: "PEX3" = 0.0, None, "Variation of curvature Efx with load squared [-]";
        pex4: "PEX4" = 0.0, None, "Factor in curvature Efx while driving [-]";
        pkx1: "PKX1" = 20.0, None, "Longitudinal slip stiffness Kfx/Fz at Fznom [-]";
        pkx2: "PKX2" = 0.0, None, "Variation of slip stiffness Kfx/Fz with load [-]";
        pkx3: "PKX3" = 0.0, None, "Exponent in slip stiffness Kfx/Fz with load [-]";
        phx1: "PHX1" = 0.0, None, "Horizontal shift Shx at Fznom [-]";
        phx2: "PHX2" = 0.0, None, "Variation of shift Shx with load [-]";
        pvx1: "PVX1" = 0.0, None, "Vertical shift Svx/Fz at Fznom [-]";
        pvx2: "PVX2" = 0.0, None, "Variation of shift Svx/Fz with load [-]";
        ppx1: "PPX1" = 0.0, None, "linear influence of inflation pressure on longitudinal slip stiffness [-]";
        ppx2: "PPX2" = 0.0, None, "quadratic influence of inflation pressure on longitudinal slip stiffness [-]";
        ppx3: "PPX3" = 0.0, None, "linear influence of inflation pressure on peak longitudinal friction [-]";
        ppx4: "PPX4" = 0.0, None, "quadratic influence of inflation pressure on peak longitudinal friction [-]";
        rbx1: "RBX1" = 20.0, None, "Slope factor for combined slip Fx reduction [-]";
        rbx2: "RBX2" = 15.0, None, "Variation of slope Fx reduction with kappa [-]";
        rbx3: "RBX3" = 0.0, None, "Influence of camber on stiffness for Fx combined [-]";
        rcx1: "RCX1" = 1.0, None, "Shape factor for combined slip Fx reduction [-]";
        rex1: "REX1" = 0.0, None, "Curvature factor of combined Fx [-]";
        rex2: "REX2" = 0.0, None, "Curvature factor of combined Fx with load [-]";
        rhx1: "RHX1" = 0.0, None, "Shift factor for combined slip Fx reduction [-]";
        ptx1: "PTX1" = 0.0, None, "MF 5.2 relaxation length SigKap0/Fz at Fznom [-]";
        ptx2: "PTX2" = 0.0, None, "MF 5.2 variation of SigKap0/Fz with load [-]";
        ptx3: "PTX3" = 0.0, None, "MF 5.2 variation of SigKap0/Fz with exponent of load [-]";
    }
    Overturning overturning, "OVERTURNING_COEFFICIENTS", "`[OVERTURNING_COEFFICIENTS]`: Mx coefficients." {
        qsx1: "QSX1" = 0.0, None, "Vertical shift of overturning moment [-]";
        qsx2: "QSX2" = 0.0, None, "Camber induced overturning couple [-]";
        qsx3: "QSX3" = 0.0, None, "Fy induced overturning couple [-]";
        qsx4: "QSX4" = 5.0, None, "Mixed load lateral force and camber on Mx [-]";
        qsx5: "QSX5" = 1.0, None, "Load effect on Mx with lateral force and camber [-]";
        qsx6: "QSX6" = 10.0, None, "B-factor of load with Mx [-]";
        qsx7: "QSX7" = 0.0, None, "Camber with load on Mx [-]";
        qsx8: "QSX8" = 0.0, None, "Lateral force with load on Mx [-]";
        qsx9: "QSX9" = 0.4, None, "B-factor of lateral force with load on Mx [-]";
        qsx10: "QSX10" = 0.0, None, "Vertical force with camber on Mx [-]";
        qsx11: "QSX11" = 5.0, None, "B-factor of vertical force with camber on Mx [-]";
        qsx12: "QSX12" = 0.0, None, "Camber squared induced overturning moment [-]";
        qsx13: "QSX13" = 0.0, None, "Lateral force induced overturning moment [-]";
        qsx14: "QSX14" = 0.0, None, "Lateral force induced overturning moment with camber [-]";
        ppmx1: "PPMX1" = 0.0, None, "Influence of inflation pressure on overturning moment [-]";
    }
    Lateral lateral, "LATERAL_COEFFICIENTS", "`[LATERAL_COEFFICIENTS]`: Fy coefficients." {
        pcy1: "PCY1" = 1.3, None, "Shape factor Cfy for lateral forces [-]";
        pdy1: "PDY1" = 1.1, None, "Lateral friction Muy [-]";
        pdy2: "PDY2" = -0.15, None, "Variation of friction Muy with load [-]";
        pdy3: "PDY3" = 0.0, None, "Variation of friction Muy with squared camber [-]";
        pey1: "PEY1" = 0.0, None, "Lateral curvature Efy at Fznom [-]";
        pey2: "PEY2" = 0.0, None, "Variation of curvature Efy with load [-]";
        pey3: "PEY3" = 0.0, None, "Zero order camber dependency of curvature Efy [-]";
        pey4: "PEY4" = 0.0, None, "Variation of curvature Efy with camber [-]";
        pey5: "PEY5" = 0.0, None, "Variation of curvature Efy with camber squared [-]";
        pky1: "PKY1" = -20.0, None, "Maximum value of stiffness Kfy/Fznom [-]";
        pky2: "PKY2" = 1.0, None, "Load at which Kfy reaches maximum value [-]";
        pky3: "PKY3" = 0.0, None, "Variation of Kfy/Fznom with camber [-]";
        pky4: "PKY4" = 2.0, None, "Curvature of stiffness Kfy [-]";
        pky5: "PKY5" = 0.0, None, "Peak stiffness variation with camber squared [-]";
        pky6: "PKY6" = -1.0, None, "Fy camber stiffness factor [-]";
        pky7: "PKY7" = 0.0, None, "Vertical load dependency of camber stiffness [-]";
        phy1: "PHY1" = 0.0, None, "Horizontal shift Shy at Fznom [-]";
        phy2: "PHY2" = 0.0, None, "Variation of shift Shy with load [-]";
        pvy1: "PVY1" = 0.0, None, "Vertical shift in Svy/Fz at Fznom [-]";
        pvy2: "PVY2" = 0.0, None, "Variation of shift Svy/Fz with load [-]";
        pvy3: "PVY3" = 0.0, None, "Variation of shift Svy/Fz with camber [-]";
        pvy4: "PVY4" = 0.0, None, "Variation of shift Svy/Fz with camber and load [-]";
        ppy1: "PPY1" = 0.0, None, "influence of inflation pressure on cornering stiffness [-]";
        ppy2: "PPY2" = 0.0, None, "influence of inflation pressure on dependency of nominal tyre load on cornering stiffness [-]";
        ppy3: "PPY3" = 0.0, None, "linear influence of inflation pressure on lateral peak friction [-]";
        ppy4: "PPY4" = 0.0, None, "quadratic influence of inflation pressure on lateral peak friction [-]";
        ppy5: "PPY5" = 0.0, None, "Influence of inflation pressure on camber stiffness [-]";
        rby1: "RBY1" = 10.0, None, "Slope factor for combined Fy reduction [-]";
        rby2: "RBY2" = 10.0, None, "Variation of slope Fy reduction with alpha [-]";
        rby3: "RBY3" = 0.0, None, "Shift term for alpha in slope Fy reduction [-]";
        rby4: "RBY4" = 0.0, None, "Influence of camber on stiffness of Fy combined [-]";
        rcy1: "RCY1" = 1.0, None, "Shape factor for combined Fy reduction [-]";
        rey1: "REY1" = 0.0, None, "Curvature factor of combined Fy [-]";
        rey2: "REY2" = 0.0, None, "Curvature factor of combined Fy with load [-]";
        rhy1: "RHY1" = 0.0, None, "Shift factor for combined Fy reduction [-]";
        rhy2: "RHY2" = 0.0, None, "Shift factor for combined Fy reduction with load [-]";
        rvy1: "RVY1" = 0.0, None, "Kappa induced side force Svyk/Muy*Fz at Fznom [-]";
        rvy2: "RVY2" = 0.0, None, "Variation of Svyk/Muy*Fz with load [-]";
        rvy3: "RVY3" = 0.0, None, "Variation of Svyk/Muy*Fz with camber [-]";
        rvy4: "RVY4" = 20.0, None, "Variation of Svyk/Muy*Fz with alpha [-]";
        rvy5: "RVY5" = 2.0, None, "Variation of Svyk/Muy*Fz with kappa [-]";
        rvy6: "RVY6" = 10.0, None, "Variation of Svyk/Muy*Fz with atan(kappa) [-]";
        phy3: "PHY3" = 0.0, None, "MF 5.2 variation of shift SHy with camber [-]";
        pty1: "PTY1" = 0.0, None, "MF 5.2 peak value of relaxation length SigAlp0/R0 [-]";
        pty2: "PTY2" = 0.0, None, "MF 5.2 value of Fz/Fznom where SigAlp0 is extreme [-]";
    }
    Rolling rolling, "ROLLING_COEFFICIENTS", "`[ROLLING_COEFFICIENTS]`: My coefficients." {
        qsy1: "QSY1" = 0.01, None, "Rolling resistance torque coefficient [-]";
        qsy2: "QSY2" = 0.0, None, "Rolling resistance torque depending on Fx [-]";
        qsy3: "QSY3" = 4.0e-4, None, "Rolling resistance torque depending on speed [-]";
        qsy4: "QSY4" = 4.0e-5, None, "Rolling resistance torque depending on speed ^4 [-]";
        qsy5: "QSY5" = 0.0, None, "Rolling resistance torque depending on camber squared [-]";
        qsy6: "QSY6" = 0.0, None, "Rolling resistance torque depending on load and camber squared [-]";
        qsy7: "QSY7" = 0.85, None, "Rolling resistance torque coefficient load dependency [-]";
        qsy8: "QSY8" = -0.4, None, "Rolling resistance torque coefficient pressure dependency [-]";
    }
    Aligning aligning, "ALIGNING_COEFFICIENTS", "`[ALIGNING_COEFFICIENTS]`: Mz coefficients." {
        qbz1: "QBZ1" = 10.0, None, "Trail slope factor for trail Bpt at Fznom [-]";
        qbz2: "QBZ2" = 0.0, None, "Variation of slope Bpt with load [-]";
        qbz3: "QBZ3" = 0.0, None, "Variation of slope Bpt with load squared [-]";
        qbz4: "QBZ4" = 0.0, None, "Variation of slope Bpt with camber [-]";
        qbz5: "QBZ5" = 0.0, None, "Variation of slope Bpt with absolute camber [-]";
        qbz9: "QBZ9" = 10.0, None, "Factor for scaling factors of slope factor Br of Mzr [-]";
        qbz10: "QBZ10" = 0.0, None, "Factor for dimensionless cornering stiffness of Br of Mzr [-]";
        qcz1: "QCZ1" = 1.1, None, "Shape factor Cpt for pneumatic trail [-]";
        qdz1: "QDZ1" = 0.12, None, "Peak trail Dpt = Dpt*(Fz/Fznom*R0) [-]";
        qdz2: "QDZ2" = 0.0, None, "Variation of peak Dpt with load [-]";
        qdz3: "QDZ3" = 0.0, None, "Variation of peak Dpt with camber [-]";
        qdz4: "QDZ4" = 0.0, None, "Variation of peak Dpt with camber squared [-]";
        qdz6: "QDZ6" = 0.0, None, "Peak residual torque Dmr = Dmr/(Fz*R0) [-]";
        qdz7: "QDZ7" = 0.0, None, "Variation of peak factor Dmr with load [-]";
        qdz8: "QDZ8" = -0.05, None, "Variation of peak factor Dmr with camber [-]";
        qdz9: "QDZ9" = 0.0, None, "Variation of peak factor Dmr with camber and load [-]";
        qdz10: "QDZ10" = 0.0, None, "Variation of peak factor Dmr with camber squared [-]";
        qdz11: "QDZ11" = 0.0, None, "Variation of Dmr with camber squared and load [-]";
        qez1: "QEZ1" = 0.0, None, "Trail curvature Ept at Fznom [-]";
        qez2: "QEZ2" = 0.0, None, "Variation of curvature Ept with load [-]";
        qez3: "QEZ3" = 0.0, None, "Variation of curvature Ept with load squared [-]";
        qez4: "QEZ4" = 0.0, None, "Variation of curvature Ept with sign of Alpha-t [-]";
        qez5: "QEZ5" = 0.0, None, "Variation of Ept with camber and sign Alpha-t [-]";
        qhz1: "QHZ1" = 0.0, None, "Trail horizontal shift Sht at Fznom [-]";
        qhz2: "QHZ2" = 0.0, None, "Variation of shift Sht with load [-]";
        qhz3: "QHZ3" = 0.0, None, "Variation of shift Sht with camber [-]";
        qhz4: "QHZ4" = 0.0, None, "Variation of shift Sht with camber and load [-]";
        ppz1: "PPZ1" = 0.0, None, "effect of inflation pressure on length of pneumatic trail [-]";
        ppz2: "PPZ2" = 0.0, None, "Influence of inflation pressure on residual aligning torque [-]";
        ssz1: "SSZ1" = 0.0, None, "Nominal value of s/R0: effect of Fx on Mz [-]";
        ssz2: "SSZ2" = 0.0, None, "Variation of distance s/R0 with Fy/Fznom [-]";
        ssz3: "SSZ3" = 0.0, None, "Variation of distance s/R0 with camber [-]";
        ssz4: "SSZ4" = 0.0, None, "Variation of distance s/R0 with load and camber [-]";
    }
    TurnSlip turn_slip, "TURNSLIP_COEFFICIENTS", "`[TURNSLIP_COEFFICIENTS]`: turn-slip coefficients." {
        pdxp1: "PDXP1" = 0.4, None, "Peak Fx reduction due to spin parameter [-]";
        pdxp2: "PDXP2" = 0.0, None, "Peak Fx reduction due to spin with varying load parameter [-]";
        pdxp3: "PDXP3" = 0.0, None, "Peak Fx reduction due to spin with kappa parameter [-]";
        pkyp1: "PKYP1" = 1.0, None, "Cornering stiffness reduction due to spin [-]";
        pdyp1: "PDYP1" = 0.4, None, "Peak Fy reduction due to spin parameter [-]";
        pdyp2: "PDYP2" = 0.0, None, "Peak Fy reduction due to spin with varying load parameter [-]";
        pdyp3: "PDYP3" = 0.0, None, "Peak Fy reduction due to spin with alpha parameter [-]";
        pdyp4: "PDYP4" = 0.0, None, "Peak Fy reduction due to square root of spin parameter [-]";
        phyp1: "PHYP1" = 1.0, None, "Fy-alpha curve lateral shift limitation [-]";
        phyp2: "PHYP2" = 0.15, None, "Fy-alpha curve maximum lateral shift parameter [-]";
        phyp3: "PHYP3" = 0.0, None, "Fy-alpha curve maximum lateral shift varying with load parameter [-]";
        phyp4: "PHYP4" = -4.0, None, "Fy-alpha curve maximum lateral shift parameter [-]";
        pecp1: "PECP1" = 0.5, None, "Camber w.r.t. spin reduction factor parameter in camber stiffness [-]";
        pecp2: "PECP2" = 0.0, None, "Camber w.r.t. spin reduction factor varying with load parameter in camber stiffness [-]";
        qdtp1: "QDTP1" = 10.0, None, "Pneumatic trail reduction factor due to turn slip parameter [-]";
        qcrp1: "QCRP1" = 0.2, None, "Turning moment at constant turning and zero forward speed parameter [-]";
        qcrp2: "QCRP2" = 0.1, None, "Turn slip moment (at alpha=90deg) parameter for increase with spin [-]";
        qbrp1: "QBRP1" = 0.1, None, "Residual (spin) torque reduction factor parameter due to side slip [-]";
        qdrp1: "QDRP1" = 1.0, None, "Turn slip moment peak magnitude parameter [-]";
    }
}

/// The Magic Formula generation a file is evaluated with.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MfVersion {
    /// MF-Tyre 5.2 / PAC2002 (FITTYP 6 or 21; also FITTYP 5 and files without FITTYP
    /// whose PROPERTY_FILE_FORMAT is PAC2002).
    Mf52,
    /// MF 6.1 (FITTYP 61): adds inflation pressure.
    Mf61,
    /// MF 6.2 (FITTYP 62): adds the camber- and Fy-dependent vertical model.
    Mf62,
}

/// Text values of the file.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Header {
    /// `[MDI_HEADER] FILE_TYPE`.
    pub file_type: String,
    /// `[MDI_HEADER] FILE_VERSION`.
    pub file_version: f64,
    /// `[MDI_HEADER] FILE_FORMAT`.
    pub file_format: String,
    /// `[MODEL] TYRESIDE` (`LEFT`/`RIGHT`, as written). MFeval does not mirror; neither do we.
    pub tyreside: String,
    /// `[MODEL] PROPERTY_FILE_FORMAT`.
    pub property_file_format: String,
    /// `[MODEL] FUNCTION_NAME`.
    pub function_name: String,
}

impl Coefficients {
    /// The loaded radius below which the bottoming spring carries load: RIM_RADIUS +
    /// BOTTOM_OFFST [m].
    pub fn bottom_radius(&self) -> f64 {
        self.dimension.rim_radius + self.vertical.bottom_offst
    }
}

/// A property file read into SI values.
#[derive(Debug, Clone, PartialEq)]
pub struct MfParams {
    /// Text values.
    pub header: Header,
    /// The units the file was written in (values here are already SI).
    pub units: UnitSystem,
    /// The formula generation, from FITTYP.
    pub version: MfVersion,
    /// Every numeric value, in SI.
    pub c: Coefficients,
    /// `[SHAPE]`, `[DEFLECTION_LOAD_CURVE]`, `[BOTTOMING_CURVE]` tables, in SI
    /// (deflections in m, forces in N; `[SHAPE]` is dimensionless).
    pub tables: Vec<Table>,
    /// Entries of unknown sections or keys, as written (file units).
    pub extra: Vec<Entry>,
}

/// Text-valued keys: (section, key).
const TEXT_KEYS: [(&str, &str); 5] = [
    ("MDI_HEADER", "FILE_TYPE"),
    ("MDI_HEADER", "FILE_FORMAT"),
    ("MODEL", "TYRESIDE"),
    ("MODEL", "PROPERTY_FILE_FORMAT"),
    ("MODEL", "FUNCTION_NAME"),
];

/// Sections that carry no numeric coefficient of ours but are known.
const OTHER_SECTIONS: [&str; 6] = [
    "MDI_HEADER",
    "UNITS",
    "SHAPE",
    "DEFLECTION_LOAD_CURVE",
    "BOTTOMING_CURVE",
    "TIRE_CONDITIONS",
];

impl MfParams {
    /// Interprets a parsed document: units, defaults, scoping, version.
    pub(crate) fn from_document(
        doc: &Document,
        origin: &str,
    ) -> Result<(Self, Vec<TirWarning>), TirError> {
        let mut warnings = Vec::new();
        let mut units = UnitSystem::SI;
        for e in doc.entries.iter().filter(|e| e.section == "UNITS") {
            let name = match &e.value {
                RawValue::Text(s) => s.clone(),
                RawValue::Number(_) => e.text.clone(),
            };
            if !units.set(&e.key, &name) {
                if ["LENGTH", "FORCE", "ANGLE", "MASS", "TIME"].contains(&e.key.as_str()) {
                    return Err(TirError::UnknownUnit {
                        origin: origin.into(),
                        line: e.line,
                        key: e.key.clone(),
                        unit: name,
                    });
                }
                warnings.push(TirWarning {
                    line: e.line,
                    message: format!("[UNITS] unknown key {} ignored", e.key),
                });
            }
        }
        let mut header = Header {
            file_version: 3.0,
            ..Header::default()
        };
        let mut c = Coefficients::default();
        let mut extra = Vec::new();
        let mut seen: Vec<(&str, &str, usize)> = Vec::new();
        for (name, line) in &doc.sections {
            let known = OTHER_SECTIONS.contains(&name.as_str())
                || Coefficients::SECTIONS.iter().any(|(s, _)| s == name);
            if !known {
                warnings.push(TirWarning {
                    line: *line,
                    message: format!("unknown section [{name}] kept, not used"),
                });
            }
        }
        for e in doc.entries.iter().filter(|e| e.section != "UNITS") {
            if let Some((_, key)) = TEXT_KEYS.iter().find(|(_, k)| *k == e.key) {
                let text = e.text.clone();
                match *key {
                    "FILE_TYPE" => header.file_type = text,
                    "FILE_FORMAT" => header.file_format = text,
                    "TYRESIDE" => header.tyreside = text,
                    "PROPERTY_FILE_FORMAT" => header.property_file_format = text,
                    _ => header.function_name = text,
                }
                continue;
            }
            if e.key == "FILE_VERSION" {
                header.file_version = number(e, origin)?;
                continue;
            }
            let home = Coefficients::SECTIONS
                .iter()
                .find(|(s, keys)| *s == e.section && keys.iter().any(|(k, _)| *k == e.key))
                .or_else(|| {
                    Coefficients::SECTIONS
                        .iter()
                        .find(|(_, keys)| keys.iter().any(|(k, _)| *k == e.key))
                });
            let Some((section, keys)) = home else {
                warnings.push(TirWarning {
                    line: e.line,
                    message: format!("unknown key [{}] {} kept, not used", e.section, e.key),
                });
                extra.push(e.clone());
                continue;
            };
            if *section != e.section {
                warnings.push(TirWarning {
                    line: e.line,
                    message: format!(
                        "key {} found in [{}], expected in [{section}]; used",
                        e.key, e.section
                    ),
                });
            }
            let dim = keys
                .iter()
                .find(|(k, _)| *k == e.key)
                .map_or(Dim::None, |(_, d)| *d);
            let value = number(e, origin)? * units.factor(dim);
            let key = keys
                .iter()
                .find(|(k, _)| *k == e.key)
                .map_or("", |(k, _)| *k);
            if let Some((_, _, first)) = seen.iter().find(|(s, k, _)| s == section && *k == key) {
                warnings.push(TirWarning {
                    line: e.line,
                    message: format!("duplicate key [{section}] {key} (first on line {first}); the last value is used"),
                });
            } else {
                seen.push((section, key, e.line));
            }
            c.set(section, key, value);
        }
        let version = version(&c, &header, origin, &mut warnings)?;
        let tables = doc
            .tables
            .iter()
            .map(|t| {
                let mut t = t.clone();
                if t.section != "SHAPE" {
                    for row in &mut t.rows {
                        if let [pen, fz, ..] = row.as_mut_slice() {
                            *pen *= units.factor(Dim::Length);
                            *fz *= units.factor(Dim::Force);
                        }
                    }
                }
                t
            })
            .collect();
        let params = MfParams {
            header,
            units,
            version,
            c,
            tables,
            extra,
        };
        params.validate(origin, &mut warnings)?;
        Ok((params, warnings))
    }

    /// Rejects values the equations cannot use; warns about questionable ones.
    fn validate(&self, origin: &str, warnings: &mut Vec<TirWarning>) -> Result<(), TirError> {
        let c = &self.c;
        let invalid = |key: &str, message: String| TirError::InvalidValue {
            origin: origin.into(),
            key: key.into(),
            message,
        };
        let positive = [
            ("[DIMENSION] UNLOADED_RADIUS", c.dimension.unloaded_radius),
            ("[VERTICAL] FNOMIN", c.vertical.fnomin),
            (
                "[VERTICAL] VERTICAL_STIFFNESS",
                c.vertical.vertical_stiffness,
            ),
            (
                "[OPERATING_CONDITIONS] NOMPRES",
                c.operating_conditions.nompres,
            ),
            ("[MODEL] LONGVL", c.model.longvl),
            ("[MODEL] VXLOW", c.model.vxlow),
            ("[SCALING_COEFFICIENTS] LFZO", c.scaling.lfzo),
        ];
        for (key, v) in positive {
            if v.is_nan() || v <= 0.0 {
                return Err(invalid(key, format!("must be > 0, found {v}")));
            }
        }
        // The validity ranges clamp the inputs: a range must not be empty.
        let ranges = [
            (
                "[VERTICAL_FORCE_RANGE] FZMIN",
                "FZMAX",
                c.load_range.fzmin,
                c.load_range.fzmax,
            ),
            (
                "[LONG_SLIP_RANGE] KPUMIN",
                "KPUMAX",
                c.long_slip_range.kpumin,
                c.long_slip_range.kpumax,
            ),
            (
                "[SLIP_ANGLE_RANGE] ALPMIN",
                "ALPMAX",
                c.slip_angle_range.alpmin,
                c.slip_angle_range.alpmax,
            ),
            (
                "[INCLINATION_ANGLE_RANGE] CAMMIN",
                "CAMMAX",
                c.inclination_range.cammin,
                c.inclination_range.cammax,
            ),
            (
                "[INFLATION_PRESSURE_RANGE] PRESMIN",
                "PRESMAX",
                c.pressure_range.presmin,
                c.pressure_range.presmax,
            ),
        ];
        for (key, max_key, lo, hi) in ranges {
            if lo > hi || lo.is_nan() || hi.is_nan() {
                return Err(invalid(
                    key,
                    format!("must not exceed {max_key}: {lo} > {hi}"),
                ));
            }
        }
        let (r0, fz0, cz) = (
            c.dimension.unloaded_radius,
            c.vertical.fnomin,
            c.vertical.vertical_stiffness,
        );
        if (cz * r0 / fz0).powi(2) - 4.0 * c.vertical.q_fz2 < 0.0 {
            return Err(invalid(
                "[VERTICAL] Q_FZ2",
                format!(
                    "(VERTICAL_STIFFNESS·R0/FNOMIN)² − 4·Q_FZ2 < 0: no real Q_FZ1 (Q_FZ2 = {})",
                    c.vertical.q_fz2
                ),
            ));
        }
        if c.vertical.q_fz1 != 0.0 {
            let derived = ((cz * r0 / fz0).powi(2) - 4.0 * c.vertical.q_fz2).sqrt();
            if ((c.vertical.q_fz1 - derived) / derived).abs() > 1e-3 {
                warnings.push(TirWarning {
                    line: 0,
                    message: format!(
                        "Q_FZ1 = {} differs from the value {derived:.6} implied by VERTICAL_STIFFNESS; \
                         the derived value is used (as MFeval does)",
                        c.vertical.q_fz1
                    ),
                });
            }
        }
        let o = &c.overturning;
        let new_set = [o.qsx12, o.qsx13, o.qsx14].iter().any(|v| *v != 0.0);
        let old_set = [
            o.qsx1, o.qsx2, o.qsx3, o.qsx4, o.qsx5, o.qsx6, o.qsx7, o.qsx8, o.qsx9, o.qsx10,
            o.qsx11,
        ]
        .iter()
        .any(|v| *v != 0.0);
        if new_set && old_set {
            warnings.push(TirWarning {
                line: 0,
                message:
                    "QSX1–QSX11 and QSX12–QSX14 are both non-zero; Mx uses both sets (as MFeval)"
                        .into(),
            });
        }
        Ok(())
    }
}

/// The numeric value of an entry, or an error naming its line, column and key.
fn number(e: &Entry, origin: &str) -> Result<f64, TirError> {
    match e.value {
        RawValue::Number(v) => Ok(v),
        RawValue::Text(_) => Err(TirError::BadNumber {
            origin: origin.into(),
            line: e.line,
            column: e.column,
            key: format!("[{}] {}", e.section, e.key),
            text: e.text.clone(),
        }),
    }
}

/// Dispatch on FITTYP (`ecosystem.md` §1.4).
fn version(
    c: &Coefficients,
    header: &Header,
    origin: &str,
    warnings: &mut Vec<TirWarning>,
) -> Result<MfVersion, TirError> {
    let fittyp = c.model.fittyp;
    let err = |message: String| TirError::UnsupportedVersion {
        origin: origin.into(),
        message,
    };
    match fittyp as i64 {
        _ if fittyp.fract() != 0.0 => Err(err(format!("{fittyp} is not an integer"))),
        6 | 21 => Ok(MfVersion::Mf52),
        61 => Ok(MfVersion::Mf61),
        62 => Ok(MfVersion::Mf62),
        5 => {
            warnings.push(TirWarning {
                line: 0,
                message: "FITTYP 5 (MF-Tyre 5.0) evaluated with the MF 5.2 equations".into(),
            });
            Ok(MfVersion::Mf52)
        }
        0 => {
            let format = header.property_file_format.to_ascii_uppercase();
            if format.contains("PAC2002") || format.contains("MF_05") || format.contains("MF5") {
                warnings.push(TirWarning {
                    line: 0,
                    message: format!(
                        "no FITTYP; PROPERTY_FILE_FORMAT '{}' read as MF 5.2",
                        header.property_file_format
                    ),
                });
                Ok(MfVersion::Mf52)
            } else {
                Err(err("missing, and PROPERTY_FILE_FORMAT does not name PAC2002: expected 6, 21, 61 or 62".into()))
            }
        }
        other => Err(err(format!(
            "{other} is not supported: expected 6 or 21 (MF 5.2), 61 (MF 6.1) or 62 (MF 6.2)"
        ))),
    }
}
