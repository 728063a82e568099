// The `medium:` and `interaction:` sections (SPEC 12): their key tables (key_table.hpp),
// which drive the reading with validation and the exact resolved description
// (exact_text.hpp), plus the checks that involve several keys (phi0 <= 40) and the platelet
// shapes of `claydem pair` and custom templates.
#include "engine/config/config_sections.hpp"

#include <cstdio>
#include <optional>
#include <string_view>

#include "physics/unit_parse.hpp"
#include "physics/units.hpp"

namespace claydem::engine {
namespace {

using physics::Dimension;
using physics::InteractionParams;
using physics::MediumParams;

constexpr std::string_view kNever = "never";

// The YAML keywords of the enumerations are their physics::toString names; these lists say
// which values exist.
constexpr physics::DebyeConvention kDebyeConventions[] = {physics::DebyeConvention::Si,
                                                          physics::DebyeConvention::PaperEq3};
constexpr physics::Integration kIntegrations[] = {physics::Integration::Exact,
                                                  physics::Integration::Bands};
constexpr physics::ContactRadius kContactRadii[] = {physics::ContactRadius::EqualVolumeSphere,
                                                    physics::ContactRadius::HalfThickness,
                                                    physics::ContactRadius::EqualAreaDisc};
constexpr physics::ColloidForces kColloidForces[] = {physics::ColloidForces::Printed,
                                                     physics::ColloidForces::EnergyGradient};
constexpr physics::ContactPoint kContactPoints[] = {physics::ContactPoint::Region,
                                                    physics::ContactPoint::ClosestPoints};

// The units each quantity is written back in (UnitPreference::FirstListed: these sections'
// resolved text has always kept the first unit up to 6 digits).
constexpr UnitChoice kKelvin[] = {{1.0, "K"}};
constexpr UnitChoice kVolts[] = {{1e-3, "mV"}, {1.0, "V"}};
constexpr UnitChoice kJoules[] = {{units::kJoule, "J"}, {1.0, "zJ"}};
constexpr UnitChoice kNanometres[] = {{1.0, "nm"}};
constexpr UnitChoice kDegrees[] = {{units::kDegree, "deg"}, {1.0, "rad"}};
constexpr UnitChoice kMegapascals[] = {{1.0, "MPa"}};
constexpr UnitChoice kNewtonsPerMetre[] = {{units::kNewtonPerMetre, "N/m"}, {1.0, "pN/nm"}};
// Stored as ions per nm^3, written in mol/L.
constexpr UnitChoice kMolPerLitre[] = {{units::ionDensityFromMolPerLitre(1.0), "mol/L"}};

constexpr QuantityFormat kNumber{Dimension::Dimensionless, {}};
constexpr QuantityFormat kAngle{Dimension::Angle, kDegrees, UnitPreference::FirstListed};
constexpr QuantityFormat kLength{Dimension::Length, kNanometres, UnitPreference::FirstListed};

// interaction.skip_vdw_between: `never` or [from, to], two angles in [0, 90 deg], from <= to.
void readSkipVdw(SectionReader& reader, InteractionParams& params) {
  Diagnostics& diagnostics = reader.diagnostics();
  const YAML::Node skipVdw = reader.find("skip_vdw_between");
  const std::string skipVdwPath = joinKeyPath(reader.path(), "skip_vdw_between");
  const std::string skipVdwExpected = "a list of two angles, e.g. [10 deg, 80 deg], or never";
  if (!skipVdw.IsDefined() || isWord(skipVdw, kNever)) return;
  if (!skipVdw.IsSequence() || skipVdw.size() != 2) {
    diagnostics.rejectNode(skipVdw, skipVdwPath, "must be a list of two angles", skipVdwExpected);
    return;
  }
  std::optional<double> bounds[2];
  for (size_t i = 0; i < 2; ++i) {
    const std::string elementPath = skipVdwPath + "[" + std::to_string(i) + "]";
    bounds[i] = diagnostics.quantityOf(skipVdw[i], elementPath, Dimension::Angle);
    if (bounds[i] && !ranges::kAcuteAngle.accepts(*bounds[i])) {
      diagnostics.rejectNode(skipVdw[i], elementPath, ranges::kAcuteAngle.requirement,
                             physics::describeExpected(Dimension::Angle));
      bounds[i].reset();
    }
  }
  if (!bounds[0] || !bounds[1]) return;
  if (*bounds[0] > *bounds[1]) {
    diagnostics.add(skipVdw, skipVdwPath,
                    "the first angle must not exceed the second, got [\"" + skipVdw[0].Scalar() +
                        "\", \"" + skipVdw[1].Scalar() + "\"]",
                    skipVdwExpected);
    return;
  }
  params.skipVdwFrom = *bounds[0];
  params.skipVdwTo = *bounds[1];
}

YAML::Node describeSkipVdw(const InteractionParams& params) {
  if (params.skipVdwFrom < 0 || params.skipVdwTo < 0) return YAML::Node(std::string(kNever));
  YAML::Node range(YAML::NodeType::Sequence);
  range.push_back(angleText(params.skipVdwFrom));
  range.push_back(angleText(params.skipVdwTo));
  range.SetStyle(YAML::EmitterStyle::Flow);
  return range;
}

}  // namespace

const KeyTable<MediumParams>& mediumKeys() {
  using M = MediumParams;
  static const QuantityFormat kConcentration{
      Dimension::Concentration, kMolPerLitre, UnitPreference::FirstListed, 0.0,
      [](double molPerLitre) { return units::ionDensityFromMolPerLitre(molPerLitre); }};
  static const KeyTable<M> table = {
      quantityKey<M>("temperature", &M::temperature,
                     {Dimension::Temperature, kKelvin, UnitPreference::FirstListed},
                     ranges::kPositive, "T"),
      quantityKey<M>("concentration", &M::ionDensity, kConcentration, ranges::kPositive,
                     "ion concentration n (each species)"),
      quantityKey<M>("valence", &M::valence, kNumber, ranges::kPositive, "v"),
      quantityKey<M>("relative_permittivity", &M::relativePermittivity, kNumber, ranges::kPositive,
                     "ε of the pore water"),
      quantityKey<M>("surface_potential", &M::surfacePotential,
                     {Dimension::Potential, kVolts, UnitPreference::FirstListed},
                     ranges::kNonNegative, "ψ0"),
      quantityKey<M>("hamaker", &M::hamaker,
                     {Dimension::Energy, kJoules, UnitPreference::FirstListed}, ranges::kPositive,
                     "A"),
      enumKey<M>("debye_convention", &M::debyeConvention, kDebyeConventions,
                 "si: κ = √(2 n v² e² / (ε ε0 k T)); paper_eq3: the printed Eq. 3"),
  };
  return table;
}

const KeyTable<InteractionParams>& contactKeys() {
  using I = InteractionParams;
  static const KeyTable<I> table = {
      quantityKey<I>("modulus", &I::contactModulus,
                     {Dimension::Pressure, kMegapascals, UnitPreference::FirstListed},
                     ranges::kPositive, "E in K_n = 2 E R (Eq. 16)"),
      quantityKey<I>("normal_stiffness", &I::normalStiffness,
                     {Dimension::Stiffness, kNewtonsPerMetre, UnitPreference::FirstListed},
                     ranges::kPositive, "K_n given directly; overrides modulus")
          .writtenWhen([](const I& params) { return params.normalStiffness > 0; })
          .documentedAs("unset"),
      quantityKey<I>("stiffness_ratio", &I::stiffnessRatio, kNumber, ranges::kPositive,
                     "ξ_k = K_n / K_s"),
      quantityKey<I>("friction", &I::friction, kNumber, ranges::kNonNegative, "μ"),
      quantityKey<I>("rolling_friction", &I::rollingFriction, kNumber, ranges::kNonNegative, "μ_r"),
      enumKey<I>("radius", &I::contactRadius, kContactRadii, "R_k of each platelet"),
      enumKey<I>("point", &I::contactPoint, kContactPoints, "where the contact force acts"),
  };
  return table;
}

const KeyTable<InteractionParams>& interactionKeys() {
  using I = InteractionParams;
  static const KeyTable<I> table = {
      enumKey<I>("integration", &I::integration, kIntegrations,
                 "exact (closed forms over the overlap) or bands (the paper's band sums)"),
      integerKey<I>("bands", &I::bands, 1, 4096, "N_x for bands"),
      quantityKey<I>("cutoff", &I::cutoff, kLength, ranges::kPositive,
                     "no double-layer or van der Waals force beyond this net distance"),
      quantityKey<I>("mechanical_gap", &I::mechanicalGap, kLength, ranges::kNonNegative,
                     "d_m: below it the colloidal forces keep their values at d_m"),
      quantityKey<I>("vdw_switch_angle", &I::vdwSwitchAngle, kAngle, ranges::kAcuteAngle,
                     "above this θ, van der Waals uses the edge-to-face cuboid (Eq. 12)"),
      quantityKey<I>("skip_dl_above", &I::skipDoubleLayerAbove, kAngle, ranges::kAcuteAngle,
                     "speed option: no double layer above this θ", Keyword{kNever, -1}),
      customKey<I>("skip_vdw_between", readSkipVdw, describeSkipVdw,
                   "speed option: [from, to], no van der Waals for θ in the range")
          .documentedAs(kNever),
      quantityKey<I>("parallel_tolerance", &I::parallelTolerance, kAngle, ranges::kAcuteAngle,
                     "below this θ the contact uses the mid-plane normal"),
      quantityKey<I>("dlvo_scale", &I::dlvoScale, kNumber, ranges::kNonNegative,
                     "multiplies the double-layer and van der Waals forces (a study knob)"),
      enumKey<I>("colloid_forces", &I::colloidForces, kColloidForces,
                 "printed (SPEC 4-6) or energy_gradient (a study option: minus the gradient of "
                 "the same parts' energy)"),
      sectionKey<I>("contact", contactKeys(), "the mechanical contact (SPEC 8)"),
  };
  return table;
}

physics::MediumParams readMedium(const YAML::Node& node, const std::string& path,
                                 Diagnostics& diagnostics) {
  MediumParams params = MediumParams::paperTable1(0.16);
  if (!checkSectionKeys(mediumKeys(), node, path, diagnostics)) return params;
  SectionReader reader(node, path, diagnostics);
  const size_t errorsBefore = diagnostics.items().size();
  readKeyValues(mediumKeys(), reader, params);

  // physics::Medium tabulates the Poisson-Boltzmann solution up to phi0 = 40.
  if (diagnostics.items().size() == errorsBefore) {
    const double phi0 = params.valence * units::kElementaryChargeSI * params.surfacePotential /
                        (units::kBoltzmannSI * params.temperature);
    if (phi0 > 40.0) {
      char detail[128];
      std::snprintf(detail, sizeof detail,
                    "too large: phi0 = v e psi0 / (k T) = %.4g exceeds 40 at this temperature "
                    "and valence",
                    phi0);
      const YAML::Node where = findKey(node, "surface_potential").IsDefined()
                                   ? findKey(node, "surface_potential")
                                   : node;
      diagnostics.add(where, joinKeyPath(path, "surface_potential"), detail);
    }
  }
  return params;
}

physics::InteractionParams readInteraction(const YAML::Node& node, const std::string& path,
                                           Diagnostics& diagnostics) {
  InteractionParams params;
  readSection(interactionKeys(), node, path, params, diagnostics);
  // The energies are the exact integrals over I: the band sums have no energy to differentiate.
  if (params.colloidForces == physics::ColloidForces::EnergyGradient &&
      params.integration == physics::Integration::Bands) {
    diagnostics.add(findKey(node, "colloid_forces"), joinKeyPath(path, "colloid_forces"),
                    "energy_gradient needs integration: exact (the energies are exact integrals "
                    "over the overlap; bands have none)");
  }
  return params;
}

YAML::Node describeMedium(const physics::MediumParams& params) {
  return describeSection(mediumKeys(), params);
}

YAML::Node describeInteraction(const physics::InteractionParams& params) {
  return describeSection(interactionKeys(), params);
}

std::optional<geometry::Prism> readPrismNode(const YAML::Node& node, const std::string& path,
                                             Diagnostics& diagnostics) {
  double unitValue = units::kMetre;  // a bare number means SI (SPEC 1)
  bool unitOk = true;
  const YAML::Node unitNode = findKey(node, "polygon_unit");
  if (unitNode.IsDefined()) {
    const Result<double> unit = unitNode.IsScalar()
                                    ? physics::lengthUnitFactor(unitNode.Scalar())
                                    : Result<double>::failure("must be a unit name, e.g. \"um\"");
    if (unit) {
      unitValue = unit.value();
    } else {
      diagnostics.add(unitNode, joinKeyPath(path, "polygon_unit"), unit.error());
      unitOk = false;
    }
  }

  const std::string polygonPath = joinKeyPath(path, "polygon");
  const std::string polygonExpected = "a list of [x, y] vertices, e.g. [[0, 0], [1, 0], [0, 1]]";
  std::optional<geometry::ConvexPolygon> polygon;
  const YAML::Node polygonNode = findKey(node, "polygon");
  if (!polygonNode.IsDefined()) {
    diagnostics.missing(node, "polygon", path, polygonExpected);
  } else if (!polygonNode.IsSequence()) {
    diagnostics.rejectNode(polygonNode, polygonPath, "must be a list of vertices", polygonExpected);
  } else {
    std::vector<Vec2> vertices;
    bool verticesOk = true;
    for (size_t i = 0; i < polygonNode.size(); ++i) {
      const YAML::Node vertex = polygonNode[i];
      const std::string vertexPath = polygonPath + "[" + std::to_string(i) + "]";
      if (!vertex.IsSequence() || vertex.size() != 2) {
        diagnostics.rejectNode(vertex, vertexPath, "must be a vertex [x, y]", polygonExpected);
        verticesOk = false;
        continue;
      }
      Vec2 point;
      for (int axis = 0; axis < 2; ++axis) {
        const std::optional<double> coordinate = diagnostics.quantityOf(
            vertex[static_cast<size_t>(axis)], vertexPath + "[" + std::to_string(axis) + "]",
            Dimension::Length, unitValue);
        if (coordinate) {
          point[axis] = *coordinate;
        } else {
          verticesOk = false;
        }
      }
      vertices.push_back(point);
    }
    if (verticesOk && unitOk) {
      Result<geometry::ConvexPolygon> created =
          geometry::ConvexPolygon::create(std::move(vertices));
      if (created) {
        polygon = std::move(created).value();
      } else {
        diagnostics.add(polygonNode, polygonPath, created.error(),
                        "a strictly convex polygon, vertices in order");
      }
    }
  }

  const std::optional<double> thickness =
      diagnostics.quantity(node, "thickness", path, Dimension::Length, std::nullopt);
  if (!thickness) return std::nullopt;
  const YAML::Node thicknessNode = findKey(node, "thickness");
  const std::string thicknessPath = joinKeyPath(path, "thickness");
  if (!(*thickness > 0)) {
    // Also reported when the polygon is bad, so both problems show at once.
    diagnostics.rejectNode(thicknessNode, thicknessPath, "must be > 0",
                           physics::describeExpected(Dimension::Length));
    return std::nullopt;
  }
  if (!polygon) return std::nullopt;
  Result<geometry::Prism> prism = geometry::Prism::create(*polygon, *thickness);
  if (!prism) {
    diagnostics.add(thicknessNode, thicknessPath, prism.error(),
                    physics::describeExpected(Dimension::Length));
    return std::nullopt;
  }
  return std::move(prism).value();
}

}  // namespace claydem::engine
