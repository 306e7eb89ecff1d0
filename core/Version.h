#pragma once
/// The program version, written into every file EuroSim produces.
namespace eurosim {
const char* version_string();
}  // namespace eurosim
