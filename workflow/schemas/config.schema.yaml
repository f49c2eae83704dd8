$schema: "https://json-schema.org/draft/2020-12/schema"
title: sealdyn study configuration
description: >
  One study of the mechanical face seal: the film face, fluid and pressures (film jobs), the shaft
  and the 11-DOF model (dynamics jobs), the speeds (one film and one dynamics job each). SI units;
  speeds in rpm. Validated by sealio.config.validate_config, which first turns YAML-1.1 text such
  as "1e-6" into numbers wherever a number is wanted, fills the defaults below, then checks the
  physics (radius order, a gap that stays open, sample rate, load coordinates, ...).
type: object
additionalProperties: false
required: [speeds_rpm, face, fluid, pressure]

$defs:
  positive:
    type: number
    exclusiveMinimum: 0
  non_negative:
    type: number
    minimum: 0
  speed_range:
    type: object
    description: "speeds start, start + step, ... up to stop (included when on the grid), rpm"
    additionalProperties: false
    required: [start, stop, step]
    properties:
      start: {$ref: "#/$defs/non_negative", units: rpm, description: first speed}
      stop: {$ref: "#/$defs/non_negative", units: rpm, description: last speed (included when on the grid)}
      step: {$ref: "#/$defs/positive", units: rpm, description: spacing}
  value_range:
    type: object
    description: "values start, start + step, ... up to stop (included when on the grid)"
    additionalProperties: false
    required: [start, stop, step]
    properties:
      start: {type: number, description: first value}
      stop: {type: number, description: last value (included when on the grid)}
      step: {$ref: "#/$defs/positive", description: spacing}
  load:
    type: object
    description: >
      A load on one coordinate, or rotating in the plane of two coordinates (y-z). Amplitude in N
      (N m on theta1/theta2), scaled by (speed / reference speed)^speed_exponent; order = multiple
      of the shaft speed, 0 = constant from t = 0.
    additionalProperties: false
    required: [name, dofs, amplitude, order]
    properties:
      name: {type: string, minLength: 1, description: label of the load}
      dofs:
        type: array
        minItems: 1
        maxItems: 2
        items: {type: string}
        description: one coordinate, or two for a load rotating in their plane
      amplitude: {type: number, units: N or N m, description: amplitude (N m on theta1/theta2)}
      order: {$ref: "#/$defs/non_negative", units: "1", description: "multiple of the shaft speed; 0 = constant from t = 0"}
      phase: {type: number, default: 0.0, units: rad, description: phase of the harmonic}
      speed_exponent: {type: number, default: 0.0, units: "1", description: "amplitude scales as (speed / reference speed)^speed_exponent"}
      reference_speed_rpm:
        $ref: "#/$defs/positive"
        units: rpm
        description: speed at which the amplitude is as given (only matters with a speed_exponent)

properties:
  study:
    type: string
    description: results go to results/<study>/; letters, digits, '.', '_', '-'
    pattern: "^[A-Za-z0-9][A-Za-z0-9._-]*$"
    maxLength: 100
    default: example
  speeds_rpm:
    type: array
    units: rpm
    description: shaft speeds, whole numbers; one film and one dynamics job each
    minItems: 1
    uniqueItems: true
    items: {$ref: "#/$defs/positive"}

  face:
    type: object
    description: the contact annulus, h = h0 + coning*(r - r_i) + amplitude*cos(count*theta)
    additionalProperties: false
    required: [inner_radius, outer_radius, film_thickness]
    properties:
      inner_radius: {$ref: "#/$defs/positive", units: m, description: "inner radius r_i of the contact annulus"}
      outer_radius: {$ref: "#/$defs/positive", units: m, description: "outer radius r_o"}
      film_thickness: {$ref: "#/$defs/positive", units: m, description: "h0, the gap at the inner radius"}
      coning: {type: number, default: 0.0, units: rad, description: "radial slope of the gap (positive: opens towards r_o)"}
      waviness:
        type: object
        additionalProperties: false
        default: {}
        properties:
          amplitude: {type: number, default: 0.0, units: m, description: circumferential waviness amplitude}
          count: {type: integer, minimum: 0, default: 0, units: "1", description: waves per revolution}
  roughness:
    type: object
    additionalProperties: false
    default: {}
    description: >
      the faces' roughness in the film (docs/model.md, "The film at the roughness scale"):
      smooth, or Patir & Cheng's average flow model with its published fits; face.film_thickness
      is then the nominal separation of the faces' mean planes
    properties:
      model: {enum: [smooth, patir_cheng], default: smooth, description: "smooth: the smooth-film Reynolds equation; patir_cheng: flow factors, mean gap, shear-stress factors"}
      rms: {$ref: "#/$defs/positive", default: 3.0e-7, units: m, description: "sigma, the combined RMS height of both faces"}
      orientation: {$ref: "#/$defs/positive", default: 1.0, units: "1", description: "Peklenik gamma = correlation length circumferential / radial (1: isotropic; > 1 a circumferential lay), 1/9 to 9"}
      rotating_share: {type: number, minimum: 0, maximum: 1, default: 0.5, units: "1", description: "sigma_rotating^2 / sigma^2: the shear flow factor's sign and size (0.5: faces alike, none)"}
  fluid:
    type: object
    additionalProperties: false
    required: [viscosity]
    properties:
      viscosity: {$ref: "#/$defs/positive", units: Pa s, description: dynamic viscosity}
      cavitation_pressure:
        type: [number, "null"]
        minimum: 0
        default: 0.0
        units: Pa
        description: absolute cavitation pressure; null switches cavitation off
      cavitation_model:
        enum: [jfo, reynolds]
        default: jfo
        description: >
          jfo: mass-conserving (Jakobsson-Floberg-Olsson / Elrod-Adams: pressure and film
          fraction, leakage that balances); reynolds: the Swift-Stieber condition p >= p_cav alone,
          which creates and destroys liquid in the cavitated zone
      viscosity_law:
        enum: [constant, walther, vogel]
        default: constant
        description: >
          the viscosity against temperature: constant (fluid.viscosity at every temperature),
          walther (ASTM D341 through fluid.walther's two datasheet points, mu = density nu),
          vogel (mu = a exp(b / (T - c)), fluid.vogel); the isothermal film takes the law at
          thermal.sealed_temperature
      walther:
        type: object
        additionalProperties: false
        default: {}
        description: "ASTM D341 datasheet points (ISO VG 32 by default); viscosity_law: walther"
        properties:
          kinematic_viscosity_40C: {$ref: "#/$defs/positive", default: 3.2e-5, units: m^2/s, description: kinematic viscosity at 313.15 K}
          kinematic_viscosity_100C: {$ref: "#/$defs/positive", default: 5.4e-6, units: m^2/s, description: "kinematic viscosity at 373.15 K (smaller than at 40 C)"}
      vogel:
        type: object
        additionalProperties: false
        default: {}
        description: "mu = a exp(b / (T - c)), an oil fit by default; viscosity_law: vogel"
        properties:
          a: {$ref: "#/$defs/positive", default: 6.48e-5, units: Pa s, description: Vogel prefactor}
          b: {$ref: "#/$defs/positive", default: 842.6, units: K, description: Vogel temperature scale}
          c: {$ref: "#/$defs/non_negative", default: 173.8, units: K, description: "Vogel temperature offset (the law needs T > c)"}
      density: {$ref: "#/$defs/positive", default: 870.0, units: kg/m^3, description: "liquid density (ISO VG 32)"}
      specific_heat: {$ref: "#/$defs/positive", default: 1950.0, units: J/(kg K), description: liquid specific heat}
      thermal_conductivity: {$ref: "#/$defs/positive", default: 0.13, units: W/(m K), description: liquid thermal conductivity (Becker's correlation)}
  thermal:
    type: object
    additionalProperties: false
    default: {}
    description: the film's temperature (docs/model.md "The film at its temperature")
    properties:
      model:
        enum: [isothermal, global, rings]
        default: isothermal
        description: >
          isothermal: the film at sealed_temperature; global: one face temperature from the heat
          balance with the conductance face -> sealed liquid; rings: steady conduction in both
          rings' meridian sections (rings.*), the face temperature T_f(r) and mu(T_f(r))
      sealed_temperature: {$ref: "#/$defs/positive", default: 313.15, units: K, description: "T_s, the sealed liquid's temperature in the seal chamber, away from the faces: what the convection cools the rings to (and the isothermal film's)"}
      conductance:
        oneOf: [{$ref: "#/$defs/positive"}, {const: auto}]
        default: auto
        units: W/K
        description: "conductance face -> sealed liquid of the global model; auto: the rings' response to a uniform face flux"
      convection:
        type: object
        additionalProperties: false
        default: {}
        properties:
          rotating:
            oneOf: [{$ref: "#/$defs/non_negative"}, {const: becker}]
            default: becker
            units: W/(m^2 K)
            description: "h_c on the rotating ring's wetted surfaces; becker: Becker's (1963) rotating-cylinder correlation in the liquid at sealed_temperature"
          stationary:
            oneOf: [{$ref: "#/$defs/non_negative"}, {const: becker}]
            default: becker
            units: W/(m^2 K)
            description: "h_c on the stationary ring's wetted surfaces; becker: the same correlation on its own outer diameter at stationary_swirl times the shaft speed (the liquid the rotor swirls past it)"
          stationary_swirl:
            type: number
            minimum: 0
            maximum: 1
            default: 0.5
            units: "1"
            description: "the stationary ring's becker at this fraction of the shaft speed: the liquid only swirls past it (core swirl ~0.4-0.5, Daily & Nece 1960); 1: the full speed"
      deformation: {type: boolean, default: false, description: "thermal coning: the rings' thermoelastic displacement joins the gap (model rings)"}
  rings:
    type: object
    additionalProperties: false
    default: {}
    description: the two rings' meridian sections and materials (paper Table 1; thermal model rings or conductance auto)
    properties:
      rotating:
        type: object
        additionalProperties: false
        default: {}
        description: "the rotating ring: carbon-graphite, ID 63 / OD 80 mm x 30 mm"
        properties:
          inner_radius: {$ref: "#/$defs/positive", default: 0.0315, units: m, description: bore radius}
          outer_radius: {$ref: "#/$defs/positive", default: 0.040, units: m, description: outer radius}
          length: {$ref: "#/$defs/positive", default: 0.030, units: m, description: axial length}
          conductivity: {$ref: "#/$defs/positive", default: 10.0, units: W/(m K), description: "thermal conductivity k_s"}
          expansion: {type: number, default: 4.9e-6, units: 1/K, description: "thermal expansion coefficient alpha"}
          youngs_modulus: {$ref: "#/$defs/positive", default: 1.3e+10, units: Pa, description: "Young's modulus"}
          poisson_ratio: {type: number, default: 0.2, units: "1", description: "Poisson ratio (-1 to 0.5)"}
          density: {$ref: "#/$defs/positive", default: 1850.0, units: kg/m^3, description: "density: the ring's mass, I_p and I_t in the tilt model (carbon graphite)"}
      stationary:
        type: object
        additionalProperties: false
        default: {}
        description: "the stationary ring: silicon carbide, ID 60 / OD 75 mm x 10 mm"
        properties:
          inner_radius: {$ref: "#/$defs/positive", default: 0.030, units: m, description: bore radius}
          outer_radius: {$ref: "#/$defs/positive", default: 0.0375, units: m, description: outer radius}
          length: {$ref: "#/$defs/positive", default: 0.010, units: m, description: axial length}
          conductivity: {$ref: "#/$defs/positive", default: 120.0, units: W/(m K), description: "thermal conductivity k_s"}
          expansion: {type: number, default: 4.3e-6, units: 1/K, description: "thermal expansion coefficient alpha"}
          youngs_modulus: {$ref: "#/$defs/positive", default: 4.1e+11, units: Pa, description: "Young's modulus"}
          poisson_ratio: {type: number, default: 0.15, units: "1", description: "Poisson ratio (-1 to 0.5)"}
          density: {$ref: "#/$defs/positive", default: 3100.0, units: kg/m^3, description: "density: the ring's mass and inertias in the tilt model (sintered SiC)"}
  pressure:
    type: object
    additionalProperties: false
    required: [inner, outer]
    properties:
      inner: {$ref: "#/$defs/non_negative", units: Pa, description: "absolute pressure at r = inner_radius"}
      outer: {$ref: "#/$defs/non_negative", units: Pa, description: "absolute pressure at r = outer_radius (the sealed side)"}
  operating:
    type: object
    additionalProperties: false
    default: {}
    properties:
      gap:
        enum: [balanced, imposed]
        default: balanced
        description: >
          balanced: h0 from the force balance film + asperities = closing force (face.film_thickness
          only starts the search); imposed: h0 = face.film_thickness
  closing:
    type: object
    description: "closing force F_close = A [p_low + B (p_high - p_low) + p_sp], A = pi (r_o^2 - r_i^2), the sealed (higher) pressure acting on the balanced area"
    additionalProperties: false
    default: {}
    properties:
      balance_ratio: {$ref: "#/$defs/positive", default: 0.75, units: "1", description: "balance ratio B of the seal"}
      spring_pressure: {$ref: "#/$defs/non_negative", default: 1.5e+5, units: Pa, description: "spring pressure p_sp = spring force / face area"}
  contact:
    type: object
    additionalProperties: false
    default: {}
    properties:
      model:
        enum: [asperity, hertz_series]
        default: asperity
        description: >
          asperity: Greenwood-Williamson asperity contact in parallel with the film (carries load
          at small gaps, stiffness k_e + k_asp); hertz_series: the paper's eq. 12, a Hertz contact
          stiffness in series with the film, k_nx3 = (1/k_e + 1/k_c)^-1, carrying no load
      stiffness:
        $ref: "#/$defs/positive"
        default: 4.32e+8
        units: N/m
        description: "Hertz contact stiffness k_c of the faces in k_nx3 = (1/k_e + 1/k_c)^-1 (paper Table 3); hertz_series only"
      roughness:
        $ref: "#/$defs/positive"
        default: 3.0e-7
        units: m
        description: "sigma_s, standard deviation of the summit heights of the combined surface (lapped carbon Rq 0.2-0.3 um with SiC 0.1 um); asperity only"
      asperity_density:
        $ref: "#/$defs/positive"
        default: 6.667e+9
        units: 1/m^2
        description: "eta, summits per unit area (eta R sigma_s = 0.04, inside Greenwood & Williamson's 0.03-0.05); asperity only"
      asperity_radius:
        $ref: "#/$defs/positive"
        default: 2.0e-5
        units: m
        description: "R, summit radius; asperity only"
      modulus:
        $ref: "#/$defs/positive"
        default: 2.45e+10
        units: Pa
        description: "E', combined modulus 1/E' = (1 - nu1^2)/E1 + (1 - nu2^2)/E2: carbon-graphite 25 GPa, nu 0.2, on SiC 415 GPa, nu 0.16 (Munro 1997); asperity only"
      friction_coefficient:
        $ref: "#/$defs/non_negative"
        default: 0.1
        units: "1"
        description: "mu_c, boundary friction of the asperities in contact (carbon on SiC in a liquid 0.05-0.1); asperity only"
  mesh:
    type: object
    additionalProperties: false
    default: {}
    properties:
      radial: {type: integer, minimum: 1, default: 16, units: "1", description: elements across the face width}
      circumferential: {type: integer, minimum: 3, default: 192, units: "1", description: elements around}
      order: {type: integer, enum: [1, 2], default: 2, units: "1", description: "Lagrange order: 1 (P1) or 2 (curved P2)"}
      file:
        type: string
        minLength: 1
        description: >
          optional external triangle mesh of the annulus (any meshio format), used instead of
          radial/circumferential; a relative path is taken from the working directory

  impedance:
    type: object
    description: >
      the film's dynamic impedance Z(i omega) (docs/model.md, "The film's impedance"): sampled
      over the band, reduced to a few internal states for the dynamics (dynamics.film_element)
    additionalProperties: false
    default: {}
    properties:
      enabled: {type: boolean, default: true, units: "-", description: "false: the film jobs skip the impedance (its cost grows with the mesh: docs/performance.md); dynamics.film_element must then be coefficients"}
      max_frequency: {$ref: "#/$defs/positive", default: 5000.0, units: Hz, description: "the band [0, max_frequency] sampled and fitted by the reduced element: above the model's highest mode of interest"}
      frequencies:
        type: array
        items: {type: number, minimum: 0}
        default: []
        units: Hz
        description: extra frequencies at which the film file stores Z exactly
      tolerance: {$ref: "#/$defs/positive", default: 0.01, units: "1", description: "the reduced element's largest relative error over the band, max |W (Z_r - Z) W| / |W Z W| (W = diag(1, 1/r_o, 1/r_o))"}
      samples: {type: integer, minimum: 4, default: 48, units: "1", description: "frequencies of the fit (0, then geometric from 0.02 of the rotation frequency to max_frequency), a check between every other two of them, and 1x, 2x the rotation frequency"}

  paraview:
    type: object
    description: the film's fields for ParaView, written by each detailed speed's film job
    additionalProperties: false
    default: {}
    properties:
      formats:
        type: array
        items: {type: string, enum: [vtu, xdmf]}
        uniqueItems: true
        default: [vtu]
        units: "1"
        description: >
          paraview/<n>rpm.vtu (one file) and/or paraview/<n>rpm.xdmf with its heavy data in
          paraview/<n>rpm.h5; the same fields either way, so one is the default; [] writes none

  map:
    type: object
    description: the dense speed grid of the stability map and the operating curve
    additionalProperties: false
    default: {}
    properties:
      speeds_rpm:
        units: rpm
        description: >
          speeds of the map (a list, or a range start/stop/step): film coefficients, operating
          point, modes, stability and harmonic response at each; default: speeds_rpm
        oneOf:
          - type: array
            minItems: 1
            uniqueItems: true
            items: {$ref: "#/$defs/non_negative"}
          - $ref: "#/$defs/speed_range"
      batch:
        type: integer
        minimum: 1
        default: 16
        units: "1"
        description: >
          map speeds per job: the sorted speeds are cut into consecutive batches of this many,
          one job each (adding speeds at the end adds jobs and reruns only the last, partly
          filled batch; inserting one reruns the batches from it on)
  sweep:
    type: object
    description: >
      a product grid over scalar config keys, by dotted path (e.g. closing.balance_ratio): each
      a list of values or a range start/stop/step; every combination gets its own map, and
      study.h5 tabulates them with one dimension per swept key
    default: {}
    additionalProperties:
      oneOf:
        - type: array
          minItems: 1
          uniqueItems: true
          items: {type: number}
        - $ref: "#/$defs/value_range"

  shaft:
    type: object
    description: simply supported shaft; ring positions measured from the left support
    additionalProperties: false
    default: {}
    properties:
      diameter: {$ref: "#/$defs/positive", default: 0.057, units: m, description: shaft diameter}
      length: {$ref: "#/$defs/positive", default: 1.5, units: m, description: span between the simple supports}
      youngs_modulus: {$ref: "#/$defs/positive", default: 2.1e+11, units: Pa, description: "Young's modulus (steel; not stated in the paper)"}
      stationary_ring_position: {$ref: "#/$defs/positive", default: 0.2, units: m, description: "stationary ring's station from the left support (L1)"}
      rotating_ring_position: {$ref: "#/$defs/positive", default: 0.35, units: m, description: "rotating ring's station from the left support (L1 + L2)"}

  dynamics:
    type: object
    additionalProperties: false
    default: {}
    properties:
      duration: {$ref: "#/$defs/positive", default: 5.0, units: s, description: simulated response from rest}
      sample_rate: {$ref: "#/$defs/positive", default: 20000.0, units: Hz, description: samples of the time histories}
      damping_ratio:
        type: number
        minimum: 0
        exclusiveMaximum: 1
        default: 0.02
        units: "1"
        description: modal damping ratio added to the film damping (0 = the paper's undamped model)
      preset: {enum: [paper, seated], default: paper, description: "spring network: paper (the paper's reading) or seated (stationary ring held by its seat)"}
      model:
        enum: [paper, tilt]
        default: paper
        description: "coordinates: paper (the 11 of the paper's eq. 1) or tilt (+ ay1, az1, ay2, az2: the rings' tilts, rad; needs the film's moment coefficients film_stiffness_matrix / film_damping_matrix); docs/model.md, Tilt"
      mount:
        type: object
        additionalProperties: false
        default: {}
        description: "angular support of each ring, per tilt axis (tilt model); the paper gives none: estimates"
        properties:
          stationary_stiffness: {$ref: "#/$defs/non_negative", default: 2.0e+3, units: N m/rad, description: "stationary ring's seat / O-ring"}
          stationary_damping: {$ref: "#/$defs/non_negative", default: 2.0, units: N m s/rad, description: "stationary ring's seat / O-ring"}
          rotating_stiffness: {$ref: "#/$defs/non_negative", default: 5.0e+4, units: N m/rad, description: "rotating ring's seat on the shaft"}
          rotating_damping: {$ref: "#/$defs/non_negative", default: 5.0, units: N m s/rad, description: "rotating ring's seat on the shaft"}
          rotating_damping_frame:
            enum: [rotating, stationary]
            default: rotating
            description: "rotating: the seat's dashpot turns with the shaft (circulatory stiffness Omega D_r, internal damping); stationary: the earlier model, for comparison"
      inertia_transverse_stationary:
        type: [number, "null"]
        exclusiveMinimum: 0
        default: null
        units: kg m^2
        description: "stationary ring's transverse inertia about its mass centre; null: the ring's own from rings.stationary (section, density); refused below it"
      inertia_transverse_rotating:
        type: [number, "null"]
        exclusiveMinimum: 0
        default: null
        units: kg m^2
        description: "rotating ring's transverse inertia about its mass centre; null: the ring's own from rings.rotating; refused below it and below I_p / 2"
      inertia_polar_rotating:
        type: [number, "null"]
        exclusiveMinimum: 0
        default: null
        units: kg m^2
        description: "rotating ring's polar inertia in its gyroscopic term; null: the ring's own from rings.rotating; refused below it and above 2 I_t (no rigid body has more)"
      mass_centre_offset_rotating:
        $ref: "#/$defs/non_negative"
        default: 0.015
        units: m
        description: "the rotating ring's mass centre behind its face (0 to its length): couples its tilt and radial motion"
      shaft_slope:
        type: boolean
        default: true
        description: "the rotating ring's seat sits on the bending shaft (its slope and angular stiffness at the ring's station); false: on a shaft that stays square"
      runout:
        $ref: "#/$defs/non_negative"
        default: 1.0e-4
        units: rad
        description: "tilt of the rotating face to the shaft axis, turning at 1x (tilt model)"
      initial_misalignment:
        type: number
        default: 0.0
        units: rad
        description: "stationary ring's seat tilt about y, through its mount (tilt model)"
      film_element:
        type: string
        enum: [impedance, coefficients]
        default: impedance
        units: "-"
        description: >
          impedance: the film as its impedance, K_inf + s C and the reduced element's internal
          states (exact K + s C for a film without memory); coefficients: K + i omega C with K the
          quasi-static stiffness (the earlier element, kept to compare)
      axial_film_stiffness:
        type: [number, "null"]
        exclusiveMinimum: 0
        default: null
        units: N/m
        description: "k_nx3 imposed; null: from the film solve of each speed (paper: 6.6e+5)"
      axial_film_damping:
        type: [number, "null"]
        minimum: 0
        default: null
        units: N s/m
        description: "c_e imposed; null: from the film solve of each speed (paper: 0.0)"
      parameters:
        type: object
        description: >
          dynamics.SealParameters fields (masses kg, inertias kg m^2, stiffnesses N/m or N m/rad);
          unset fields keep the package defaults, unknown names are rejected by SealParameters
        default: {}
        additionalProperties: {type: number}
      loads:
        type: array
        description: "loads of the time response; default: dynamics.default_loads() (paper Table 2)"
        items: {$ref: "#/$defs/load"}
      spectrum:
        type: object
        additionalProperties: false
        default: {}
        properties:
          window: {enum: [hann, boxcar], default: hann, description: window of the opening-force spectrum}
          peaks: {type: integer, minimum: 1, default: 5, units: "1", description: number of spectrum peaks reported}
      campbell:
        type: object
        additionalProperties: false
        default: {}
        properties:
          orders:
            type: array
            minItems: 1
            items: {$ref: "#/$defs/positive"}
            default: [1, 2, 3]
            units: "1"
            description: excitation orders (multiples of the shaft speed) drawn and checked
          margin:
            type: number
            exclusiveMinimum: 0
            exclusiveMaximum: 1
            default: 0.1
            units: "1"
            description: "flag a speed where |f_exc - f_n| < margin * f_n"
