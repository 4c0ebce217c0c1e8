#pragma once
#include <string>

#include <glm/glm.hpp>

namespace vislab::volume {

// Where a volume's voxels are in the world: world = direction * (spacing * index) + origin, index (i, j, k) =
// (x, y, z) as everywhere in the core. Formats with an anatomical frame (NIfTI, NRRD with a space, MetaImage)
// give world coordinates in RAS+ (x to the patient's right, y anterior, z superior, as nibabel reports them);
// the others give them as stored, with `anatomical` false.
struct Geometry {
  glm::dvec3 spacing{1.0};    // voxel size along i, j, k (world units, > 0)
  glm::dvec3 origin{0.0};     // world position of voxel (0, 0, 0)
  glm::dmat3 direction{1.0};  // columns: unit world directions of the i, j and k axes
  bool anatomical = false;    // world is RAS+

  // The 4 x 4 index-to-world affine (direction cosines x spacing, plus origin) and its inverse.
  glm::dmat4 indexToWorld() const;
  glm::dmat4 worldToIndex() const;
  glm::dvec3 toWorld(glm::dvec3 index) const;
  glm::dvec3 toIndex(glm::dvec3 world) const;
  double minSpacing() const;
  // True when world and index coordinates are the same (unit spacing, identity, no offset).
  bool isIdentity() const;
};

// Spacing, direction and origin of an affine whose columns are the world steps of the index axes. Columns of
// zero length (or a singular matrix) are an error: vislab::Error(what, why).
Geometry geometryFromAffine(const glm::dmat4& a, bool anatomical, const std::string& what);
// The same from its parts (spacing may be negative: that axis's direction turns round).
Geometry geometryFrom(glm::dvec3 spacing, const glm::dmat3& direction, glm::dvec3 origin, bool anatomical,
                      const std::string& what);
// LPS (DICOM, ITK, NRRD's left-posterior-superior) and RAS differ in the signs of world x and y; the same
// flip turns either into the other.
Geometry flipLpsRas(Geometry g);
// nibabel's aff2axcodes: the anatomical direction each index axis points to most ("LAS": i runs to the
// left, j anterior, k superior), after taking the nearest orthonormal matrix; "" when not anatomical.
std::string orientationCode(const Geometry& g);

}  // namespace vislab::volume
