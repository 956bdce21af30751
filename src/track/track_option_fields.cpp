// The tracking option table: `tracker`, then each registered backend's own fields.
#include "track/track_option_fields.h"

#include <algorithm>
#include <string>

#include "track/tracker_registry.h"

namespace vox::track {
namespace {

using Field = OptionField<TrackVideoOptions>;

// --tracker: its choices are the backends with a summary, the default first (dlib, mesh, hybrid),
// and its help names each with its summary in that order.
Field TrackerField(const TrackerRegistry& registry) {
  const TrackVideoOptions d;
  std::vector<std::string> choices = {d.tracker};
  for (const TrackerBackend& b : registry.backends())
    if (!b.summary.empty() && b.name != d.tracker) choices.push_back(b.name);
  std::string help = "Face tracker: ";
  for (size_t i = 0; i < choices.size(); ++i)
    help += (i == 0 ? "" : ", ") + choices[i] + " (" + registry.Find(choices[i])->summary + ")";
  Field tracker = PlainField<TrackVideoOptions>("tracker", "--tracker", help,
                                                [](auto& o) -> auto& { return o.tracker; });
  tracker.choices = choices;
  tracker.legacy = "mesh";  // models from before the tracker choice were all tracked by the mesh
  return tracker;
}

std::vector<Field> MakeFields() {
  const TrackerRegistry& registry = TrackerBackends();
  std::vector<Field> fields = {TrackerField(registry)};
  // The backends' fields in the order the CLI, docs/options.md and models have listed them since
  // each appeared: dlib's, hybrid's, the mesh's; a backend added later follows, in registration
  // order.
  std::vector<std::string> order = {"dlib", "hybrid", "mesh"};
  for (const TrackerBackend& b : registry.backends())
    if (std::find(order.begin(), order.end(), b.name) == order.end()) order.push_back(b.name);
  for (const std::string& name : order)
    if (const TrackerBackend* b = registry.Find(name))
      fields.insert(fields.end(), b->fields.begin(), b->fields.end());
  return fields;
}

}  // namespace

const std::vector<Field>& TrackOptionFields() {
  static const std::vector<Field> fields = MakeFields();
  return fields;
}

}  // namespace vox::track
