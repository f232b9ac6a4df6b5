#pragma once
// The technique files' shared includes and the constructors registry.cpp calls; each is defined
// in the file of its technique.
#include "techniques/plans.hpp"
#include "techniques/technique.hpp"

namespace texbench {

TechniqueInfo nullTechnique();
TechniqueInfo gouraudTechnique();
TechniqueInfo phongTechnique();
TechniqueInfo textureTechnique();
TechniqueInfo bumpTechnique();
TechniqueInfo embossTechnique();
TechniqueInfo normalTechnique();
TechniqueInfo displacementTechnique();
TechniqueInfo tessDisplacementTechnique();
TechniqueInfo parallaxTechnique();
TechniqueInfo parallaxLimitedTechnique();
TechniqueInfo steepTechnique();
TechniqueInfo pomTechnique();
TechniqueInfo reliefTechnique();
TechniqueInfo coneTechnique();
TechniqueInfo proceduralTechnique();

}  // namespace texbench
