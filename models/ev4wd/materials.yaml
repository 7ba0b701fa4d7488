# Materials of the suspension links, as the FST 05e's (carbon tubes with bonded inserts are still the top cars' choice). Isotropic metals give youngs_modulus;
# carbon-fibre tubes give their laminate and the modulus follows by classical
# laminate theory (fst_drake/structures/laminate.py).
materials:
  cfrp_tube:
    laminate:
      # Toray T700S-class fibre in a 120 C epoxy prepreg (public datasheet
      # values for T700S: tensile modulus 230 GPa, density 1800 kg/m^3).
      fibre_areal_weight: 0.150      # kg/m^2: a common 150 g/m^2 UD prepreg
      resin_mass_fraction: 0.35      # typical UD prepreg resin content
      fibre_density: 1800.0          # kg/m^3, T700S datasheet
      matrix_density: 1200.0         # kg/m^3, cured epoxy (typical)
      fibre_modulus_axial: 230.0e9   # Pa, T700S datasheet
      fibre_modulus_transverse: 15.0e9  # Pa, typical for PAN carbon fibre (estimate)
      fibre_shear_modulus: 24.0e9    # Pa, typical for PAN carbon fibre (estimate)
      fibre_poisson: 0.20            # typical
      matrix_modulus: 3.5e9          # Pa, cured epoxy (typical)
      matrix_poisson: 0.35           # typical epoxy
      # Roll-wrapped tube: mostly axial plies with +-45 for torsion and handling;
      # 7 plies of 0.151 mm = 1.06 mm wall (engineering estimate of a FS link).
      ply_angles_deg: [0, 45, -45, 0, -45, 45, 0]
    # First-ply failure of this layup along the axis (estimate: ~60 % of a
    # quasi-UD laminate's 1.2 GPa, conservative for compression).
    axial_strength: 600.0e6
  steel_4130:
    youngs_modulus: 205.0e9          # Pa, AISI 4130 (public handbook value)
    yield_strength: 460.0e6          # Pa, AISI 4130 normalised (handbook)
  aluminium_7075_t6:
    youngs_modulus: 71.7e9           # Pa, 7075-T6 (public handbook value)
    yield_strength: 503.0e6          # Pa, 7075-T6 (handbook)
