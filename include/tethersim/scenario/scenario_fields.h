// The one declaration of every scenario key: VisitScenario() names each key
// once with its unit, range, choices, default and meaning, bound to its field
// of Scenario. The schema table, the loader and the resolved-scenario writer
// are visitors over it; so is anything else that needs every key (the
// Python module's dictionaries).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "tethersim/scenario/scenario.h"
#include "tethersim/scenario/schema.h"

namespace tethersim {

// One key as a visitor sees it: its schema entry, with `path` relative to the
// list item being visited ("x_m" inside robots[]), and whether the key is in
// use for the value at hand (a tether end's keys depend on end.type).
struct Field {
  KeyInfo info;
  bool active = true;        // false: not used by this item; not read, not written
  std::string required_for;  // an active optional key is required "for " this ("end.type robot")
};

class FieldVisitor {
 public:
  virtual ~FieldVisitor() = default;
  virtual void Number(const Field& f, double& v) = 0;
  virtual void Integer(const Field& f, int& v) = 0;
  virtual void Unsigned(const Field& f, std::uint64_t& v) = 0;
  virtual void Bool(const Field& f, bool& v) = 0;
  virtual void String(const Field& f, std::string& v) = 0;
  // A choice: index into f.info.choices.
  virtual void Choice(const Field& f, int& index) = 0;
  virtual void Vec3(const Field& f, Eigen::Vector3d& v) = 0;
  virtual void Waypoints(const Field& f, std::vector<Waypoint>& v) = 0;
  // A list of maps: the visitor sets (reading) or takes (writing) `size`, then
  // calls item(i) for each item with the item's keys relative to it.
  virtual void List(const Field& f, std::size_t& size, const std::function<void(std::size_t)>& item) = 0;
};

// A choice's names and the values they stand for; the first is the fallback
// of nothing (the loader rejects any name not in the table).
template <class E>
using ChoiceTable = std::vector<std::pair<const char*, E>>;

const ChoiceTable<SolverType>& SolverTypeChoices();
const ChoiceTable<TetherConstruction>& TetherConstructionChoices();
const ChoiceTable<BlockBody>& BlockBodyChoices();
const ChoiceTable<ObjectShape>& ObjectShapeChoices();
const ChoiceTable<BodyAxis>& BodyAxisChoices();

void VisitScenario(FieldVisitor& v, Scenario& s);

}  // namespace tethersim
