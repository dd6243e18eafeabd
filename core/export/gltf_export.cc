#include "core/export/gltf_export.h"

#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <vector>

#include <glog/logging.h>

#include "core/export/export_files.h"
#include "core/export/surface_uvs.h"

namespace deformplan {
namespace {

constexpr int kArrayBuffer = 34962;         // glTF bufferView target: vertex attributes.
constexpr int kElementArrayBuffer = 34963;  // glTF bufferView target: indices.

// Appends typed data to the model's one buffer (4-byte aligned) and returns its accessor.
class BufferWriter {
 public:
  explicit BufferWriter(tinygltf::Model* model) : model_(model) { model_->buffers.resize(1); }

  // `columns` (rows × N) as N float VEC3 / VEC2 / SCALAR elements with their min and max.
  int Floats(const Eigen::MatrixXd& columns, int target) {
    const Eigen::MatrixXf data = columns.cast<float>();
    CHECK(columns.rows() >= 1 && columns.rows() <= 3) << columns.rows() << " rows";
    const int type = columns.rows() == 3   ? TINYGLTF_TYPE_VEC3
                     : columns.rows() == 2 ? TINYGLTF_TYPE_VEC2
                                           : TINYGLTF_TYPE_SCALAR;
    const int accessor = Add(data.data(), data.size() * sizeof(float), target,
                             TINYGLTF_COMPONENT_TYPE_FLOAT, type, columns.cols());
    const Eigen::VectorXf low = data.rowwise().minCoeff(), high = data.rowwise().maxCoeff();
    model_->accessors[accessor].minValues.assign(low.data(), low.data() + low.size());
    model_->accessors[accessor].maxValues.assign(high.data(), high.data() + high.size());
    return accessor;
  }

  int Indices(const Eigen::Matrix3Xi& triangles) {
    const Eigen::Matrix<unsigned, 3, Eigen::Dynamic> data = triangles.cast<unsigned>();
    return Add(data.data(), data.size() * sizeof(unsigned), kElementArrayBuffer,
               TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, data.size());
  }

  size_t size() const { return model_->buffers[0].data.size(); }

 private:
  int Add(const void* bytes, size_t length, int target, int component, int type, size_t count) {
    std::vector<unsigned char>& buffer = model_->buffers[0].data;
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.size();
    view.byteLength = length;
    view.target = target;
    buffer.resize(buffer.size() + length);
    std::memcpy(buffer.data() + view.byteOffset, bytes, length);
    model_->bufferViews.push_back(view);
    tinygltf::Accessor accessor;
    accessor.bufferView = static_cast<int>(model_->bufferViews.size()) - 1;
    accessor.byteOffset = 0;
    accessor.componentType = component;
    accessor.type = type;
    accessor.count = count;
    model_->accessors.push_back(accessor);
    return static_cast<int>(model_->accessors.size()) - 1;
  }

  tinygltf::Model* model_;
};

int AddMaterial(tinygltf::Model* model, const std::string& name, double r, double g, double b,
                double roughness) {
  tinygltf::Material material;
  material.name = name;
  material.pbrMetallicRoughness.baseColorFactor = {r, g, b, 1.0};
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = roughness;
  material.doubleSided = true;
  model->materials.push_back(material);
  return static_cast<int>(model->materials.size()) - 1;
}

// A mesh with one triangle primitive; returns the node showing it. `normals` may be null
// (three.js and Blender then shade flat).
// `uv` < 0: no TEXCOORD_0.
int AddMeshNode(tinygltf::Model* model, const std::string& name, int position, int normal,
                int uv, int indices, int material) {
  tinygltf::Primitive primitive;
  primitive.attributes["POSITION"] = position;
  if (normal >= 0) primitive.attributes["NORMAL"] = normal;
  if (uv >= 0) primitive.attributes["TEXCOORD_0"] = uv;
  primitive.indices = indices;
  primitive.material = material;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh mesh;
  mesh.name = "mesh_" + name;  // Node names stay unique (three.js binds tracks by name).
  mesh.primitives.push_back(primitive);
  model->meshes.push_back(mesh);
  tinygltf::Node node;
  node.name = name;
  node.mesh = static_cast<int>(model->meshes.size()) - 1;
  model->nodes.push_back(node);
  return static_cast<int>(model->nodes.size()) - 1;
}

void AddStatic(tinygltf::Model* model, BufferWriter* writer, const std::string& name,
               const SurfaceMesh& mesh, int material, std::vector<int>* children) {
  const int position = writer->Floats(mesh.vertices, kArrayBuffer);
  const int indices = writer->Indices(mesh.triangles);
  children->push_back(AddMeshNode(model, name, position, -1, -1, indices, material));
}

// Frame i's node is visible (scale 1) from t_i until t_{i+1} and collapsed (scale 0) before
// and after; STEP holds each key until the next one.
void AddVisibilityChannel(BufferWriter* writer, tinygltf::Animation* clip, int node, int frame,
                          int num_frames, double time_step) {
  std::vector<double> times, scales;
  if (frame > 0) {
    times.push_back(0.0);
    scales.push_back(0.0);
  }
  times.push_back(frame * time_step);
  scales.push_back(1.0);
  if (frame + 1 < num_frames) {
    times.push_back((frame + 1) * time_step);
    scales.push_back(0.0);
  }
  const Eigen::RowVectorXd input = Eigen::Map<const Eigen::RowVectorXd>(times.data(), times.size());
  Eigen::Matrix3Xd output(3, scales.size());
  for (size_t k = 0; k < scales.size(); ++k) output.col(k).setConstant(scales[k]);
  tinygltf::AnimationSampler sampler;
  sampler.input = writer->Floats(input, 0);
  sampler.output = writer->Floats(output, 0);
  sampler.interpolation = "STEP";
  clip->samplers.push_back(sampler);
  tinygltf::AnimationChannel channel;
  channel.sampler = static_cast<int>(clip->samplers.size()) - 1;
  channel.target_node = node;
  channel.target_path = "scale";
  clip->channels.push_back(channel);
}

}  // namespace

StatusOr<std::string> AnimationToGltf(const SurfaceAnimation& animation,
                                      const SceneGeometry& geometry, double time_step,
                                      GltfContainer container) {
  if (!(time_step > 0) || !std::isfinite(time_step))
    return Status::Error("glTF export: time step must be > 0 s, got " + std::to_string(time_step));
  const int num_frames = animation.num_frames();
  if (num_frames == 0) return Status::Error("glTF export: the animation has no frames");
  // Positions and normals; with UVs, of the vertices split at UV seams (at most 3F).
  const double bytes_per_frame =
      24.0 * (animation.corner_uvs.cols() > 0 ? animation.corner_uvs.cols()
                                              : animation.num_vertices());
  if (bytes_per_frame * num_frames > std::numeric_limits<unsigned>::max())
    return Status::Error("glTF export: " + std::to_string(num_frames) + " frames of " +
                         std::to_string(animation.num_vertices()) +
                         " vertices exceed one glTF buffer (4 GiB)");

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "deformplan";
  BufferWriter writer(&model);
  const int body_material = AddMaterial(&model, "body", 0.85, 0.45, 0.25, 0.6);
  const int ground_material = AddMaterial(&model, "ground", 0.7, 0.7, 0.68, 0.9);
  const int obstacle_material = AddMaterial(&model, "obstacle", 0.45, 0.5, 0.6, 0.8);

  // Node 0: the root turning deformplan's z-up world into glTF's y-up one.
  model.nodes.emplace_back();
  model.nodes[0].name = "deformplan_world_z_up";
  const double half = std::sqrt(0.5);
  model.nodes[0].rotation = {-half, 0.0, 0.0, half};  // (x, y, z, w): −90° about x.
  std::vector<int> children;

  // With UVs, glTF needs a vertex per (surface vertex, UV) pair; the frames' positions and
  // normals are gathered onto those.
  const bool has_uvs = animation.corner_uvs.cols() > 0;
  const UvSeamSplit split = has_uvs ? SplitAtUvSeams(animation.triangles, animation.corner_uvs)
                                    : UvSeamSplit();
  const Eigen::Map<const Eigen::VectorXi> gather(split.surface_vertex.data(),
                                                 static_cast<Eigen::Index>(split.surface_vertex.size()));
  auto on_vertices = [&](const Eigen::Matrix3Xd& per_surface_vertex) -> Eigen::Matrix3Xd {
    return has_uvs ? Eigen::Matrix3Xd(per_surface_vertex(Eigen::all, gather)) : per_surface_vertex;
  };
  const int indices = writer.Indices(has_uvs ? split.triangles : animation.triangles);
  int uv = -1;
  if (has_uvs) {
    // glTF puts the UV origin at the image's top left, OBJ (and assimp) at its bottom left.
    Eigen::Matrix2Xd flipped = split.uvs;
    flipped.row(1) = 1.0 - split.uvs.row(1).array();
    uv = writer.Floats(flipped, kArrayBuffer);
  }
  tinygltf::Animation clip;
  clip.name = "plan";
  for (int i = 0; i < num_frames; ++i) {
    const int position = writer.Floats(on_vertices(animation.positions[i]), kArrayBuffer);
    const int normal = writer.Floats(on_vertices(animation.normals[i]), kArrayBuffer);
    const int node =
        AddMeshNode(&model, FrameStem(i), position, normal, uv, indices, body_material);
    if (i > 0) model.nodes[node].scale = {0.0, 0.0, 0.0};  // The rest pose shows frame 0.
    AddVisibilityChannel(&writer, &clip, node, i, num_frames, time_step);
    children.push_back(node);
  }
  model.animations.push_back(clip);
  if (geometry.ground)
    AddStatic(&model, &writer, "ground", *geometry.ground, ground_material, &children);
  for (size_t k = 0; k < geometry.obstacles.size(); ++k)
    AddStatic(&model, &writer, "obstacle_" + std::to_string(k), geometry.obstacles[k],
              obstacle_material, &children);
  model.nodes[0].children = children;
  model.buffers[0].name = "deformplan";

  tinygltf::Scene scene;
  scene.name = "deformplan";
  scene.nodes = {0};
  tinygltf::Value::Object extras;
  extras["deformplan_frames"] = tinygltf::Value(num_frames);
  extras["deformplan_time_step"] = tinygltf::Value(time_step);
  scene.extras = tinygltf::Value(extras);
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  tinygltf::TinyGLTF gltf;
  std::ostringstream out;
  if (!gltf.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/false,
                                   /*writeBinary=*/container == GltfContainer::kBinary))
    return Status::Error("glTF export: tinygltf could not serialize the model");
  return out.str();
}

}  // namespace deformplan
