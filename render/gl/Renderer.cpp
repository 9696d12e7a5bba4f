#include "render/gl/Renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "common/nav/Polygon.hpp"
#include "render/gl/BodyMesh.hpp"
#include "render/gl/Gl.hpp"
#include "render/scene/Palette.hpp"

namespace velos::render {

namespace {

// One program draws everything: still geometry (u_instanced = 0, a model matrix) and instances of
// a mesh placed, scaled and coloured per instance (bodies; doors and areas as scaled unit boxes).
// Lighting is one sun plus ambient, two-sided so that a mesh's winding does not matter.
constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_colour;
layout(location = 3) in vec3 i_position;
layout(location = 4) in vec3 i_scale;
layout(location = 5) in vec3 i_colour;
uniform mat4 u_view_proj;
uniform mat4 u_model;
uniform int u_instanced;
out vec3 v_normal;
out vec3 v_colour;
void main() {
  vec3 p = a_position;
  vec3 n = a_normal;
  vec3 c = a_colour;
  if (u_instanced == 1) {
    p = a_position * i_scale + i_position;
    n = normalize(a_normal / i_scale);
    c = i_colour;
  }
  gl_Position = u_view_proj * (u_model * vec4(p, 1.0));
  v_normal = mat3(u_model) * n;
  v_colour = c;
}
)";

constexpr const char* kFragmentShader = R"(#version 330 core
in vec3 v_normal;
in vec3 v_colour;
uniform vec3 u_light;
out vec4 o_colour;
void main() {
  float d = abs(dot(normalize(v_normal), u_light));
  o_colour = vec4(v_colour * (0.45 + 0.55 * d), 1.0);
}
)";

const Vec3 kLight = Vec3(0.35, 0.25, 0.90).normalized();

GLuint compile(GLenum kind, const char* source) {
  GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shader does not compile: ") + log);
  }
  return s;
}

struct Instance {
  float position[3];
  float scale[3];
  float colour[3];
};

/// The unit box [0,1]^3, flat-shaded: doors and blocked areas scale it.
std::vector<Vertex> unit_box() {
  std::vector<Vertex> v;
  auto face = [&](Vec3 n, Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
    for (const Vec3* p : {&a, &b, &c, &a, &c, &d})
      v.push_back({{float(p->x()), float(p->y()), float(p->z())}, {float(n.x()), float(n.y()), float(n.z())}, {1, 1, 1}});
  };
  face({0, 0, 1}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1});
  face({0, 0, -1}, {0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0});
  face({1, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1});
  face({-1, 0, 0}, {0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0});
  face({0, 1, 0}, {0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0});
  face({0, -1, 0}, {0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1});
  return v;
}

Eigen::Matrix4d look_at(const Vec3& eye, const Vec3& target, const Vec3& up_hint) {
  const Vec3 f = (target - eye).normalized();
  Vec3 up = up_hint;
  if (std::abs(f.dot(up.normalized())) > 0.999) up = Vec3::UnitY();
  const Vec3 s = f.cross(up).normalized();
  const Vec3 u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d projection(const CameraPose& p, double aspect) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  const double near = 0.1, far = 30000.0;
  if (p.orthographic) {
    const double h = p.half_height, w = h * aspect;
    m(0, 0) = 1 / w;
    m(1, 1) = 1 / h;
    m(2, 2) = -2 / (far - near);
    m(2, 3) = -(far + near) / (far - near);
    m(3, 3) = 1;
  } else {
    const double f = 1 / std::tan(p.fov_deg * M_PI / 360.0);
    m(0, 0) = f / aspect;
    m(1, 1) = f;
    m(2, 2) = (far + near) / (near - far);
    m(2, 3) = 2 * far * near / (near - far);
    m(3, 2) = -1;
  }
  return m;
}

Eigen::Matrix4f to_float(const Eigen::Matrix4d& m) { return m.cast<float>(); }

Rgb to_rgb(const palette::Colour& c) {
  return {static_cast<std::uint8_t>(std::lround(c[0] * 255)), static_cast<std::uint8_t>(std::lround(c[1] * 255)),
          static_cast<std::uint8_t>(std::lround(c[2] * 255))};
}

}  // namespace

Eigen::Matrix4d ship_to_world(const ViewState& s) {
  Eigen::Affine3d t = Eigen::Translation3d(s.ship_translation) * Eigen::AngleAxisd(s.ship_rotation.z(), Vec3::UnitZ()) *
                      Eigen::AngleAxisd(s.ship_rotation.y(), Vec3::UnitY()) * Eigen::AngleAxisd(s.ship_rotation.x(), Vec3::UnitX());
  return t.matrix();
}

palette::Colour lit(const palette::Colour& c, const Vec3& normal) {
  const double d = std::abs(normal.normalized().dot(kLight));
  const double k = 0.45 + 0.55 * d;
  return {static_cast<float>(c[0] * k), static_cast<float>(c[1] * k), static_cast<float>(c[2] * k)};
}

struct Renderer::Gl {
  GLuint program{0}, vao_static{0}, vbo_ship{0}, vao_sea{0}, vbo_sea{0};
  /// Bodies in two levels of detail sharing one instance buffer: near (a follow camera) and far.
  struct Lod {
    GLuint vao{0}, vbo{0}, ebo{0};
    GLsizei indices{0};
  } near_body, far_body;
  GLuint vbo_body_instances{0};
  GLuint vao_boxes{0}, vbo_box{0}, vbo_box_instances{0};
  GLint u_view_proj{-1}, u_model{-1}, u_instanced{-1}, u_light{-1};
  GLsizei ship_count{0}, sea_count{0}, box_count{0};
  std::vector<Instance> bodies, boxes;

  ~Gl() {
    glDeleteBuffers(1, &vbo_ship);
    glDeleteBuffers(1, &vbo_sea);
    for (Lod* l : {&near_body, &far_body}) {
      glDeleteBuffers(1, &l->vbo);
      glDeleteBuffers(1, &l->ebo);
      glDeleteVertexArrays(1, &l->vao);
    }
    glDeleteBuffers(1, &vbo_body_instances);
    glDeleteBuffers(1, &vbo_box);
    glDeleteBuffers(1, &vbo_box_instances);
    GLuint vaos[] = {vao_static, vao_sea, vao_boxes};
    glDeleteVertexArrays(3, vaos);
    glDeleteProgram(program);
  }
};

namespace {

void vertex_layout() {
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, normal)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, colour)));
}

void instance_layout() {
  for (GLuint k = 0; k < 3; ++k) {
    glEnableVertexAttribArray(3 + k);
    glVertexAttribPointer(3 + k, 3, GL_FLOAT, GL_FALSE, sizeof(Instance), reinterpret_cast<void*>(k * 3 * sizeof(float)));
    glVertexAttribDivisor(3 + k, 1);
  }
}

GLuint upload(const std::vector<Vertex>& v) {
  GLuint b = 0;
  glGenBuffers(1, &b);
  glBindBuffer(GL_ARRAY_BUFFER, b);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(Vertex)), v.data(), GL_STATIC_DRAW);
  return b;
}

}  // namespace

Renderer::Renderer(const DeckModel& model, int width, int height)
    : context_(width, height), model_(model), gl_(std::make_unique<Gl>()), hud_text_(std::max(12, height / 36)),
      label_text_(std::max(11, height / 48)) {
  Gl& g = *gl_;
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader), fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
  g.program = glCreateProgram();
  glAttachShader(g.program, vs);
  glAttachShader(g.program, fs);
  glLinkProgram(g.program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(g.program, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("shader program does not link");
  g.u_view_proj = glGetUniformLocation(g.program, "u_view_proj");
  g.u_model = glGetUniformLocation(g.program, "u_model");
  g.u_instanced = glGetUniformLocation(g.program, "u_instanced");
  g.u_light = glGetUniformLocation(g.program, "u_light");

  glGenVertexArrays(1, &g.vao_static);
  glBindVertexArray(g.vao_static);
  g.vbo_ship = upload(model.ship_triangles);
  vertex_layout();
  g.ship_count = static_cast<GLsizei>(model.ship_triangles.size());

  glGenVertexArrays(1, &g.vao_sea);
  glBindVertexArray(g.vao_sea);
  g.vbo_sea = upload(model.sea_triangles);
  vertex_layout();
  g.sea_count = static_cast<GLsizei>(model.sea_triangles.size());

  auto instanced = [](GLuint& vao, GLuint& vbo, GLuint& instances, GLsizei& count, const std::vector<Vertex>& mesh) {
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    vbo = upload(mesh);
    vertex_layout();
    glGenBuffers(1, &instances);
    glBindBuffer(GL_ARRAY_BUFFER, instances);
    instance_layout();
    count = static_cast<GLsizei>(mesh.size());
  };
  instanced(g.vao_boxes, g.vbo_box, g.vbo_box_instances, g.box_count, unit_box());
  glGenBuffers(1, &g.vbo_body_instances);
  auto lod = [&](Gl::Lod& l, const IndexedMesh& mesh) {
    glGenVertexArrays(1, &l.vao);
    glBindVertexArray(l.vao);
    l.vbo = upload(mesh.vertices);
    vertex_layout();
    glGenBuffers(1, &l.ebo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, l.ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)), mesh.indices.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo_body_instances);
    instance_layout();
    l.indices = static_cast<GLsizei>(mesh.indices.size());
  };
  lod(g.near_body, body_mesh(model.body_radius, model.body_height, 12, 3));
  lod(g.far_body, body_mesh(model.body_radius, model.body_height, 6, 1));
  glBindVertexArray(0);

  glViewport(0, 0, width, height);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
}

Renderer::~Renderer() = default;

double Renderer::body_pixels(const CameraPose& pose) const {
  if (pose.orthographic) return model_.body_radius * 2 * height() / (2 * pose.half_height);
  // The nearest the camera gets to the decks' middle, as a stand-in for the typical body.
  const double d = std::max((pose.eye - model_.bounds.center()).norm() - model_.bounds.diagonal().norm() / 4, 1.0);
  return model_.body_height * height() / (2 * d * std::tan(pose.fov_deg * M_PI / 360.0));
}

void Renderer::draw(const ViewState& state, const CameraPose& pose) {
  Gl& g = *gl_;
  const double aspect = static_cast<double>(width()) / height();
  const Eigen::Matrix4d ship = ship_to_world(state);
  Eigen::Matrix4d view = look_at(pose.eye, pose.target, pose.up);
  if (pose.ship_fixed) view = view * ship.inverse();  // the camera rides with the ship
  const Eigen::Matrix4d view_proj = projection(pose, aspect) * view;
  ship_view_proj_ = view_proj * ship;

  glClearColor(palette::kSky[0], palette::kSky[1], palette::kSky[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glUseProgram(g.program);
  const Eigen::Matrix4f vp = to_float(view_proj), sm = to_float(ship), id = Eigen::Matrix4f::Identity();
  glUniformMatrix4fv(g.u_view_proj, 1, GL_FALSE, vp.data());
  glUniform3f(g.u_light, static_cast<float>(kLight.x()), static_cast<float>(kLight.y()), static_cast<float>(kLight.z()));

  glUniform1i(g.u_instanced, 0);
  glUniformMatrix4fv(g.u_model, 1, GL_FALSE, id.data());
  glBindVertexArray(g.vao_sea);
  glDrawArrays(GL_TRIANGLES, 0, g.sea_count);

  glUniformMatrix4fv(g.u_model, 1, GL_FALSE, sm.data());
  glBindVertexArray(g.vao_static);
  glDrawArrays(GL_TRIANGLES, 0, g.ship_count);

  // Doors (a leaf when closed, a sill when open) and blocked areas: boxes, one draw call.
  g.boxes.clear();
  for (std::size_t i = 0; i < model_.doors.size(); ++i) {
    const auto& d = model_.doors[i];
    const bool open = i < state.doors_open.size() ? state.doors_open[i] : d.open;
    const double z = model_.deck_z.count(d.deck) ? model_.deck_z.at(d.deck) : 0.0;
    const auto& c = open ? palette::kDoorOpen : palette::kDoorClosed;
    const double h = open ? 0.04 : 2.1;
    if (d.outline.empty()) {
      g.boxes.push_back({{float(d.min.x()), float(d.min.y()), float(z)},
                         {float(d.max.x() - d.min.x()), float(d.max.y() - d.min.y()), float(h)},
                         {c[0], c[1], c[2]}});
      continue;
    }
    for (const auto& [lo, size] : door_tiles(i))  // a polygon hazard zone: the tiles inside it
      g.boxes.push_back({{float(lo.x()), float(lo.y()), float(z)}, {float(size), float(size), float(h)}, {c[0], c[1], c[2]}});
  }
  for (const auto& a : state.blocked) {
    const double z = model_.deck_z.count(a.deck) ? model_.deck_z.at(a.deck) : 0.0;
    const auto& c = palette::kBlocked;
    g.boxes.push_back({{float(a.min.x()), float(a.min.y()), float(z)},
                       {float(a.max.x() - a.min.x()), float(a.max.y() - a.min.y()), 0.9f},
                       {c[0], c[1], c[2]}});
  }
  glUniform1i(g.u_instanced, 1);
  if (!g.boxes.empty()) {
    glBindVertexArray(g.vao_boxes);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo_box_instances);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.boxes.size() * sizeof(Instance)), g.boxes.data(), GL_STREAM_DRAW);
    glDrawArraysInstanced(GL_TRIANGLES, 0, g.box_count, static_cast<GLsizei>(g.boxes.size()));
  }

  // Every body in one instanced draw call.
  g.bodies.resize(state.bodies.size());
  for (std::size_t i = 0; i < state.bodies.size(); ++i) {
    const Body& b = state.bodies[i];
    const auto c = palette::body(b.look, b.group);
    const float h = b.look == BodyLook::Interrupted ? 0.6f : 1.0f;  // crouched, bracing
    g.bodies[i] = {{float(b.at.x()), float(b.at.y()), float(model_.floor_z(b.deck, b.at))}, {1.0f, 1.0f, h}, {c[0], c[1], c[2]}};
  }
  if (!g.bodies.empty()) {
    const Gl::Lod& l = body_pixels(pose) >= kNearBodyPixels ? g.near_body : g.far_body;
    glBindVertexArray(l.vao);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo_body_instances);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.bodies.size() * sizeof(Instance)), g.bodies.data(), GL_STREAM_DRAW);
    // Bodies are closed and wound outward: their back faces never show, and llvmpipe drops culled
    // triangles before binning, where a crowd's cost is.
    glEnable(GL_CULL_FACE);
    glDrawElementsInstanced(GL_TRIANGLES, l.indices, GL_UNSIGNED_INT, nullptr, static_cast<GLsizei>(g.bodies.size()));
    glDisable(GL_CULL_FACE);
  }
  glBindVertexArray(0);
}

Image Renderer::render(const ViewState& state, const CameraPose& pose, bool with_overlay) {
  draw(state, pose);
  context_.finish();
  Image image = from_gl_rgba(context_.pixels(), width(), height());
  if (with_overlay) overlay(image, state);
  return image;
}

const std::vector<std::pair<Vec2, double>>& Renderer::door_tiles(std::size_t i) {
  if (door_tiles_.size() < model_.doors.size()) door_tiles_.resize(model_.doors.size());
  auto& tiles = door_tiles_[i];
  const auto& d = model_.doors[i];
  if (!tiles.empty() || d.outline.empty()) return tiles;
  const double side = std::max({0.05, (d.max.x() - d.min.x()) / 40.0, (d.max.y() - d.min.y()) / 40.0});
  for (double y = d.min.y(); y < d.max.y(); y += side)
    for (double x = d.min.x(); x < d.max.x(); x += side)
      if (nav::polygon_contains(d.outline, Vec2(x + side / 2, y + side / 2))) tiles.emplace_back(Vec2(x, y), side);
  return tiles;
}

std::optional<Eigen::Vector2d> Renderer::project(const Vec3& p) const {
  const Eigen::Vector4d c = ship_view_proj_ * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
  if (c.w() <= 1e-9) return std::nullopt;
  const double x = c.x() / c.w(), y = c.y() / c.w();
  return Eigen::Vector2d((x + 1) / 2 * width(), (1 - y) / 2 * height());
}

void Renderer::overlay(Image& image, const ViewState& s) {
  const Rgb white{255, 255, 255}, dark{20, 24, 32};
  for (const auto& l : s.labels)
    for (const auto& b : s.bodies) {
      if (b.id != l.agent) continue;
      const auto at = project(Vec3(b.at.x(), b.at.y(), model_.floor_z(b.deck, b.at) + model_.body_height + 0.25));
      if (!at) break;
      const int w = label_text_.width(l.text);
      const int x = static_cast<int>(at->x()) - w / 2, y = static_cast<int>(at->y());
      image.fill(x - 3, y - label_text_.ascender() - 2, x + w + 3, y + 4, dark, 0.6);
      label_text_.draw(image, x, y, l.text, to_rgb(palette::kAvatar));
    }

  char buf[160];
  std::vector<std::string> lines;
  lines.push_back(s.hud.case_name.empty() ? std::string("VELOS") : s.hud.case_name);
  std::snprintf(buf, sizeof buf, "t %.1f s", s.t);
  lines.emplace_back(buf);
  std::snprintf(buf, sizeof buf, "roll %+.1f\u00b0  pitch %+.1f\u00b0", s.ship_rotation.x() * 180 / M_PI, s.ship_rotation.y() * 180 / M_PI);
  lines.emplace_back(buf);
  if (s.hud.hs > 0)
    std::snprintf(buf, sizeof buf, "Hs %.1f m  Tp %.1f s  heading %.0f\u00b0", s.hud.hs, s.hud.tp, s.hud.heading * 180 / M_PI);
  else
    std::snprintf(buf, sizeof buf, "%s", s.hud.motion.empty() ? "still water" : s.hud.motion.c_str());
  lines.emplace_back(buf);
  std::snprintf(buf, sizeof buf, "arrived %zu/%zu  MIIs %zu", s.hud.arrived, s.hud.total, s.hud.miis);
  lines.emplace_back(buf);
  int w = 0;
  for (const auto& l : lines) w = std::max(w, hud_text_.width(l));
  const int pad = hud_text_.line_height() / 2, lh = hud_text_.line_height();
  image.fill(pad / 2, pad / 2, pad / 2 + w + 2 * pad, pad / 2 + static_cast<int>(lines.size()) * lh + pad, dark, 0.7);
  for (std::size_t i = 0; i < lines.size(); ++i)
    hud_text_.draw(image, pad / 2 + pad, pad / 2 + pad / 2 + hud_text_.ascender() + static_cast<int>(i) * lh, lines[i], white);
}

}  // namespace velos::render
