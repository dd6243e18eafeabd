#include "core/export/gltf_export.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cstring>
#include <string>

#include "test/testing/tiny_animation.h"

namespace deformplan {
namespace {

using testing_util::MakeTinyAnimation;

// Accessor `index` of `model` as a rows × count matrix of doubles (float components).
Eigen::MatrixXd ReadFloats(const tinygltf::Model& model, int index, int rows) {
  const tinygltf::Accessor& accessor = model.accessors.at(index);
  EXPECT_EQ(accessor.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const tinygltf::BufferView& view = model.bufferViews.at(accessor.bufferView);
  const unsigned char* bytes =
      model.buffers.at(view.buffer).data.data() + view.byteOffset + accessor.byteOffset;
  Eigen::MatrixXf values(rows, accessor.count);
  std::memcpy(values.data(), bytes, sizeof(float) * values.size());
  return values.cast<double>();
}

tinygltf::Model Parse(const std::string& bytes, GltfContainer container) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  const bool ok =
      container == GltfContainer::kBinary
          ? loader.LoadBinaryFromMemory(&model, &err, &warn,
                                        reinterpret_cast<const unsigned char*>(bytes.data()),
                                        static_cast<unsigned>(bytes.size()))
          : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(),
                                       static_cast<unsigned>(bytes.size()), "");
  EXPECT_TRUE(ok) << err;
  EXPECT_TRUE(warn.empty()) << warn;
  return model;
}

// The node named frame_NNNN, or -1.
int FrameNode(const tinygltf::Model& model, int frame) {
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%04d", frame);
  for (size_t k = 0; k < model.nodes.size(); ++k)
    if (model.nodes[k].name == name) return static_cast<int>(k);
  return -1;
}

// Scale of `node` at time t under the clip's STEP channels.
double ScaleAt(const tinygltf::Model& model, int node, double t) {
  const tinygltf::Animation& clip = model.animations.at(0);
  for (const tinygltf::AnimationChannel& channel : clip.channels) {
    if (channel.target_node != node) continue;
    EXPECT_EQ(channel.target_path, "scale");
    const tinygltf::AnimationSampler& sampler = clip.samplers.at(channel.sampler);
    EXPECT_EQ(sampler.interpolation, "STEP");
    const Eigen::MatrixXd times = ReadFloats(model, sampler.input, 1);
    const Eigen::MatrixXd scales = ReadFloats(model, sampler.output, 3);
    int key = 0;
    while (key + 1 < times.cols() && times(0, key + 1) <= t + 1e-6) ++key;
    return scales(0, key);
  }
  ADD_FAILURE() << "no channel for node " << node;
  return -1;
}

void ExpectAnimationReadsBack(GltfContainer container) {
  const int num_frames = 6;
  const double h = 0.04;
  const SurfaceAnimation animation = MakeTinyAnimation(num_frames);
  SceneGeometry geometry;
  geometry.ground = SurfaceMesh();
  geometry.ground->vertices = Eigen::Matrix3Xd::Random(3, 4);
  geometry.ground->triangles.resize(3, 2);
  geometry.ground->triangles << 0, 0, 1, 2, 2, 3;
  StatusOr<std::string> bytes = AnimationToGltf(animation, geometry, h, container);
  ASSERT_TRUE(bytes.ok()) << bytes.status().message();
  if (container == GltfContainer::kBinary) {
    EXPECT_EQ(bytes.value().substr(0, 4), "glTF");
  }
  const tinygltf::Model model = Parse(bytes.value(), container);

  ASSERT_EQ(model.animations.size(), 1u);
  EXPECT_EQ(model.animations[0].channels.size(), static_cast<size_t>(num_frames));
  const tinygltf::Value& extras = model.scenes.at(0).extras;
  EXPECT_EQ(extras.Get("deformplan_frames").GetNumberAsInt(), num_frames);
  EXPECT_DOUBLE_EQ(extras.Get("deformplan_time_step").GetNumberAsDouble(), h);
  for (int i : {0, 3, num_frames - 1}) {
    const int node = FrameNode(model, i);
    ASSERT_GE(node, 0) << i;
    const tinygltf::Primitive& primitive = model.meshes.at(model.nodes[node].mesh).primitives.at(0);
    const Eigen::MatrixXd x = ReadFloats(model, primitive.attributes.at("POSITION"), 3);
    EXPECT_LT((x - animation.positions[i]).cwiseAbs().maxCoeff(), 1e-6) << "frame " << i;
    const Eigen::MatrixXd n = ReadFloats(model, primitive.attributes.at("NORMAL"), 3);
    EXPECT_LT((n - animation.normals[i]).cwiseAbs().maxCoeff(), 1e-6) << "frame " << i;
    // Visible exactly during [t_i, t_{i+1}).
    EXPECT_EQ(ScaleAt(model, node, i * h + 0.5 * h), 1.0) << i;
    if (i > 0) {
      EXPECT_EQ(ScaleAt(model, node, (i - 0.5) * h), 0.0) << i;
    }
    if (i + 1 < num_frames) {
      EXPECT_EQ(ScaleAt(model, node, (i + 1.5) * h), 0.0) << i;
    }
  }
  int grounds = 0;
  for (const tinygltf::Node& node : model.nodes) grounds += node.name == "ground";
  EXPECT_EQ(grounds, 1);
}

TEST(AnimationToGltf, BinaryReadsBackWithFramesTimesAndPositions) {
  ExpectAnimationReadsBack(GltfContainer::kBinary);
}

TEST(AnimationToGltf, EmbeddedTextReadsBackTheSame) {
  ExpectAnimationReadsBack(GltfContainer::kEmbedded);
}

TEST(AnimationToGltf, CarriesTheUsersUvsOnVerticesSplitAtSeams) {
  SurfaceAnimation animation = MakeTinyAnimation(3);
  // Face 3 on a chart of its own: its three vertices carry a second UV.
  animation.corner_uvs.resize(2, 3 * animation.triangles.cols());
  for (Eigen::Index c = 0; c < animation.corner_uvs.cols(); ++c) {
    const int v = animation.triangles(c % 3, c / 3);
    animation.corner_uvs.col(c) = Eigen::Vector2d(0.1 * v + (c / 3 == 3 ? 0.5 : 0.0), 0.2 * v);
  }
  StatusOr<std::string> bytes =
      AnimationToGltf(animation, SceneGeometry(), 0.05, GltfContainer::kBinary);
  ASSERT_TRUE(bytes.ok()) << bytes.status().message();
  const tinygltf::Model model = Parse(bytes.value(), GltfContainer::kBinary);
  const int node = FrameNode(model, 2);
  ASSERT_GE(node, 0);
  const tinygltf::Primitive& primitive = model.meshes.at(model.nodes[node].mesh).primitives.at(0);
  ASSERT_EQ(primitive.attributes.count("TEXCOORD_0"), 1u);
  const Eigen::MatrixXd uv = ReadFloats(model, primitive.attributes.at("TEXCOORD_0"), 2);
  const Eigen::MatrixXd x = ReadFloats(model, primitive.attributes.at("POSITION"), 3);
  ASSERT_EQ(uv.cols(), 7);
  ASSERT_EQ(x.cols(), 7);
  // Every corner: the position of its surface vertex at frame 2, its UV with v flipped.
  const tinygltf::Accessor& index_accessor = model.accessors.at(primitive.indices);
  const tinygltf::BufferView& view = model.bufferViews.at(index_accessor.bufferView);
  const unsigned* indices = reinterpret_cast<const unsigned*>(
      model.buffers.at(view.buffer).data.data() + view.byteOffset + index_accessor.byteOffset);
  ASSERT_EQ(index_accessor.count, static_cast<size_t>(animation.corner_uvs.cols()));
  for (Eigen::Index c = 0; c < animation.corner_uvs.cols(); ++c) {
    const unsigned u = indices[c];
    const int v = animation.triangles(c % 3, c / 3);
    EXPECT_LT((x.col(u) - animation.positions[2].col(v)).norm(), 1e-6) << "corner " << c;
    EXPECT_NEAR(uv(0, u), animation.corner_uvs(0, c), 1e-6) << "corner " << c;
    EXPECT_NEAR(uv(1, u), 1.0 - animation.corner_uvs(1, c), 1e-6) << "corner " << c;
  }
}

TEST(AnimationToGltf, RejectsANonPositiveTimeStep) {
  StatusOr<std::string> bytes =
      AnimationToGltf(MakeTinyAnimation(2), SceneGeometry(), 0.0, GltfContainer::kBinary);
  ASSERT_FALSE(bytes.ok());
  EXPECT_NE(bytes.status().message().find("time step"), std::string::npos);
}

}  // namespace
}  // namespace deformplan
