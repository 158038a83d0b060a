// Materials: the repository's materials/ dictionaries (reduced1d --material
// NAME|FILE). A material file (OpenFOAM dictionary format, read with
// seg::Dictionary) holds
//   muI { muS; mu2; I0; source; conditions; uncertainty; }
//   grains { rhoP; phi; source; ... }            (entries it cannot cite absent)
//   segregation { default NAME|none; note; NAME { segregationVelocity;
//       dragCoefficient { type constant; c; } | { type power; c0; p0; betaP; Ir; betaI; }
//       diffusivityModel { type constant; D; } | { type shearScaled; a; D0; }
//       source; conditions; uncertainty; } ... }
// (the function object's entry names). Every number goes through the
// core's range table (seg::checkRange).
//
// NAME (no '/' and not an existing file) is looked up in the materials
// folder: $GRANSEG_MATERIALS if set, else the repository's materials/
// (a compile definition, like the default PSD).
#ifndef R1D_MATERIAL_HPP
#define R1D_MATERIAL_HPP

#include <string>
#include <vector>

#include "r1d/model.hpp"

namespace r1d
{

// The folder NAMEs are looked up in; compiledDefault: the repository's.
std::string materialsFolder(const std::string& compiledDefault);
// The materials in folder (files without a '.' that start with FoamFile
// or a comment), sorted.
std::vector<std::string> availableMaterials(const std::string& folder);
// The file of NAME|FILE; InputError listing the available names for an
// unknown NAME.
std::string resolveMaterial(const std::string& arg, const std::string& folder);

// One value a run uses and where it came from ("materials/demChute
// muI/muS", "--mu-s", "the default").
struct ValueSource
{
    std::string name;     // muS, mu2, I0, rhoP, phi, segregationVelocity, drag, c, c0, ..., D, a, D0
    std::string value;    // as printed
    std::string source;   // "material", "--mu-s", "default"
};

// The flag of a value's name ("muS" -> "--mu-s").
std::string flagOfValue(const std::string& name);

struct Material
{
    std::string name;          // the argument of --material
    std::string path;          // its file
    std::string description;
    bool hasMuS = false, hasMu2 = false, hasI0 = false, hasRhoP = false, hasPhi = false;
    seg::MuIParameters muI;
    double rhoP = 0.0, phi = 0.0;
    // the segregation set ("" if the material has none)
    std::string setName;
    std::string noSetNote;     // the file's note when it has none
    std::vector<std::string> setNames;
    std::string segregationVelocity, drag, diffusivityModel;
    double c = 0.0, p0 = 0.0, betaP = 0.0, Ir = 0.0, betaI = 0.0;
    double D = 0.0, a = 0.0, D0 = 0.0;
    std::string muISource, grainsSource, setSource;
};

// The values given on the command line (the range names muS, ..., and
// segregationVelocity, drag, diffusivity for the closure flags) override
// the material's; the others are taken from it. Throws InputError when the
// material lacks a value that was not given (naming the flags to give) or
// has no segregation set and --c/--c0 or --D/--D-a were not given. Returns
// where each value of m came from.
std::vector<ValueSource> applyMaterial(const Material& mat, const std::vector<std::string>& given,
                                       ModelParameters& m);

// Reads the material file at path; set: the segregation set to use
// ("" = the file's default). InputError naming the file, line and entry.
Material readMaterial(const std::string& path, const std::string& name, const std::string& set);

} // namespace r1d

#endif
