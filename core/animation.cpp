// core/animation.cpp
#include "core/animation.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>

#include "core/scene.h"

namespace lockstep::core::anim {

namespace {

constexpr double kPi = 3.14159265358979323846;

glm::quat toQuat(const glm::vec4& v) { return glm::quat(v.w, v.x, v.y, v.z); }
glm::vec4 fromQuat(const glm::quat& q) { return {q.x, q.y, q.z, q.w}; }

}  // namespace

glm::vec4 Channel::sample(double t) const {
    if (times.empty()) return path == Path::Scale ? glm::vec4(1) : (path == Path::Rotation ? glm::vec4(0, 0, 0, 1) : glm::vec4(0));
    const bool cubic = interp == Interp::CubicSpline;
    auto value = [&](std::size_t k) { return cubic ? values[k * 3 + 1] : values[k]; };
    if (t <= times.front()) return value(0);
    if (t >= times.back()) return value(times.size() - 1);
    const std::size_t k1 = std::size_t(std::upper_bound(times.begin(), times.end(), float(t)) - times.begin());
    const std::size_t k0 = k1 - 1;
    const double t0 = times[k0], t1 = times[k1], dt = t1 - t0;
    const float u = float((t - t0) / dt);
    switch (interp) {
        case Interp::Step:
            return value(k0);
        case Interp::Linear:
            if (path == Path::Rotation) return fromQuat(glm::slerp(toQuat(values[k0]), toQuat(values[k1]), u));  // shortest arc
            return glm::mix(values[k0], values[k1], u);
        case Interp::CubicSpline: {
            const float u2 = u * u, u3 = u2 * u, d = float(dt);
            const glm::vec4 p0 = values[k0 * 3 + 1], m0 = values[k0 * 3 + 2] * d;   // out-tangent of k0
            const glm::vec4 p1 = values[k1 * 3 + 1], m1 = values[k1 * 3 + 0] * d;   // in-tangent of k1
            glm::vec4 v = (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * m1;
            if (path == Path::Rotation) v = fromQuat(glm::normalize(toQuat(v)));
            return v;
        }
    }
    return value(k0);
}

double Clip::duration() const {
    double d = 0.0;
    for (const Channel& c : channels) d = std::max(d, c.duration());
    return d;
}

Ops trsOps(const Trs& trs) {
    Ops ops;
    if (trs.t != glm::vec3(0.0f)) ops.push_back(Op::translate(trs.t.x, trs.t.y, trs.t.z));
    const glm::quat q = glm::normalize(trs.r);
    const double w = std::clamp(double(q.w), -1.0, 1.0);
    const double s = std::sqrt(std::max(0.0, 1.0 - w * w));
    if (s > 1e-7) {
        const double angle = 2.0 * std::acos(w) * 180.0 / kPi;
        ops.push_back(Op::rotate(angle, q.x / s, q.y / s, q.z / s));
    }
    if (trs.s != glm::vec3(1.0f)) ops.push_back(Op::scale(trs.s.x, trs.s.y, trs.s.z));
    return ops;
}

namespace {

Node* findNode(Node& n, const std::string& name) {
    if (n.name == name) return &n;
    for (Node& c : n.children)
        if (Node* f = findNode(c, name)) return f;
    return nullptr;
}

}  // namespace

std::vector<std::string> bindClip(Scene& scene, const Clip& clip, const std::vector<std::pair<std::string, Trs>>& rest, bool loop) {
    std::vector<std::string> missing;
    std::map<std::string, std::vector<Channel>> byNode;
    for (const Channel& c : clip.channels) byNode[c.node].push_back(c);
    const double duration = clip.duration();
    for (auto& [name, channels] : byNode) {
        Node* n = findNode(scene.root, name);
        if (!n) { missing.push_back(name); continue; }
        Trs restTrs;
        for (const auto& r : rest) if (r.first == name) restTrs = r.second;
        auto shared = std::make_shared<const std::vector<Channel>>(std::move(channels));
        n->ops.clear();  // the TRS (rest pose overridden by the channels) becomes the whole transform
        n->animate = [shared, restTrs, duration, loop](const EvalContext& ctx) {
            double t = ctx.time;
            if (loop && duration > 0.0) t = std::fmod(t, duration);
            Trs trs = restTrs;
            for (const Channel& c : *shared) {
                const glm::vec4 v = c.sample(t);
                switch (c.path) {
                    case Path::Translation: trs.t = glm::vec3(v); break;
                    case Path::Rotation: trs.r = glm::quat(v.w, v.x, v.y, v.z); break;
                    case Path::Scale: trs.s = glm::vec3(v); break;
                }
            }
            return trsOps(trs);
        };
    }
    return missing;
}

double oscillate(double t, double amplitude, double period, double phase, double centre) {
    return centre + amplitude * std::sin(2.0 * kPi * (t / period + phase));
}

double pingPong(double t, double a, double b, double period) {
    double u = std::fmod(t / period, 1.0);
    if (u < 0) u += 1.0;
    const double tri = u < 0.5 ? u * 2.0 : 2.0 - u * 2.0;
    return a + (b - a) * tri;
}

double easedPingPong(double t, double a, double b, double period) {
    double u = std::fmod(t / period, 1.0);
    if (u < 0) u += 1.0;
    // 0..0.1 rest at a, 0.1..0.45 ease to b, 0.45..0.55 rest at b, 0.55..0.9 ease back, 0.9..1 rest.
    double k;
    if (u < 0.1) k = 0.0;
    else if (u < 0.45) k = 0.5 - 0.5 * std::cos(kPi * (u - 0.1) / 0.35);
    else if (u < 0.55) k = 1.0;
    else if (u < 0.9) k = 0.5 + 0.5 * std::cos(kPi * (u - 0.55) / 0.35);
    else k = 0.0;
    return a + (b - a) * k;
}

glm::dvec3 circle(double t, double radius, double period, double phase) {
    const double a = 2.0 * kPi * (t / period + phase);
    return {radius * std::cos(a), 0.0, -radius * std::sin(a)};  // CCW seen from +y
}

double circleHeading(double t, double period, double phase) {
    // Tangent of circle(): (-sin a, 0, -cos a). A model facing +x turned by `heading` about +y.
    const double a = 2.0 * kPi * (t / period + phase);
    return a * 180.0 / kPi + 90.0;
}

}  // namespace lockstep::core::anim
