// core/models/m07_hut.cpp — variant 7: a log hut with a chimney, an opening door and windows with shutters (walls -> roof -> chimney -> smoke; walls -> door, windows -> shutters).
#include "core/models.h"
#include "core/models/parts.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "core/animation.h"
#include "core/geometry.h"

namespace lockstep::core::models {

namespace {
using namespace parts;

constexpr float kLogR = 0.11f, kPitch = 0.2f;
constexpr float kHalfX = 1.5f, kHalfZ = 1.3f;  // log centre lines of the walls
constexpr int kRows = 10;

struct Opening { float a0, a1, y0, y1; };  // along the wall, and in height

// One wall of round logs along local x (length `len`, centred), rows starting at y = y0;
// logs crossing an opening are cut there.
void logWall(Mesh& out, const glm::mat4& place, float len, float y0, int rows, const std::vector<Opening>& openings) {
    for (int r = 0; r < rows; r++) {
        const float y = y0 + kPitch * r;
        std::vector<std::pair<float, float>> pieces = {{-len / 2, len / 2}};
        for (const Opening& o : openings) {
            if (!(y + kLogR * 0.5f > o.y0 && y - kLogR * 0.5f < o.y1)) continue;
            std::vector<std::pair<float, float>> next;
            for (auto [a, b] : pieces) {
                if (o.a1 <= a || o.a0 >= b) { next.push_back({a, b}); continue; }
                if (o.a0 > a) next.push_back({a, o.a0});
                if (o.a1 < b) next.push_back({o.a1, b});
            }
            pieces = next;
        }
        for (auto [a, b] : pieces)
            if (b - a > 0.01f) add(out, moved(cylinder(kLogR, b - a, 14, true, true), place * T(a, y, 0) * R(-90, 0, 0, 1)));
    }
}

// A window: white casing with a carved pediment, a glass pane with a cross, two shutters.
// Local frame: origin at the opening's centre in the wall's centre plane, +z out of the wall.
Node windowUnit(const std::string& name, Ops place, float w, float h, const Material& casingMat, const Material& glassM,
            const Material& shutterMat, const Material& shutterMat2) {
    Node win = group(name, std::move(place));
    const float zc = kLogR + 0.02f;
    Mesh casing = boxAt({w + 0.24f, 0.1f, 0.04f}, {0, h / 2 + 0.05f, zc});
    add(casing, boxAt({w + 0.3f, 0.1f, 0.06f}, {0, -h / 2 - 0.05f, zc + 0.01f}));  // sill
    add(casing, boxAt({0.1f, h, 0.04f}, {-w / 2 - 0.05f, 0, zc}));
    add(casing, boxAt({0.1f, h, 0.04f}, {w / 2 + 0.05f, 0, zc}));
    add(casing, moved(extrude({{-w / 2 - 0.15f, 0}, {w / 2 + 0.15f, 0}, {0, 0.22f}}, 0.04f), T(0, h / 2 + 0.1f, zc)));  // pediment
    add(casing, boxAt({w, 0.05f, 0.05f}, {0, 0.06f, 0}));  // the cross in the opening
    add(casing, boxAt({0.05f, h, 0.05f}, {0, 0, 0}));
    Node& c = win.add(part(name + "-casing", std::move(casing), casingMat));
    c.add(glassy(part(name + "-glass", boxAt({w, h, 0.01f}, {0, 0, 0.03f}), glassM)));
    for (int side : {-1, 1}) {
        // Hinged at the casing's outer edge; the leaf reaches towards the middle when closed.
        Mesh leaf = boxAt({w / 2 + 0.04f, h + 0.06f, 0.035f}, {-side * (w / 4 + 0.02f), 0, 0.0175f});
        add(leaf, boxAt({w / 2 - 0.06f, 0.06f, 0.02f}, {-side * (w / 4 + 0.02f), h / 4, 0.045f}));
        add(leaf, boxAt({w / 2 - 0.06f, 0.06f, 0.02f}, {-side * (w / 4 + 0.02f), -h / 4, 0.045f}));
        Node& sh = c.add(part(name + (side < 0 ? "-shutter-left" : "-shutter-right"), std::move(leaf), side < 0 ? shutterMat : shutterMat2,
                              {Op::translate(side * (w / 2 + 0.1f), 0, zc + 0.02f)}, Submission::Immediate));
        sh.animate = [side](const EvalContext& ctx) {
            const double a = std::max(150.0 * window(ctx.time, 0.0, 10.0, 12.0), ctx.control("shutters"));
            return Ops{Op::rotate(side * a, 0, 1, 0)};
        };
    }
    return win;
}

}  // namespace

Scene hut() {
    Scene s;
    s.name = "hut";
    s.description = "A hut with a chimney, an opening door and windows (manual variant 7)";
    s.clearColor = {0.62f, 0.76f, 0.9f, 1.0f};
    s.camera.fovy = 35.0;
    s.camera.zNear = 1.0;
    s.camera.zFar = 60.0;
    s.camera.eye = {-5.0, 4.0, 7.8};
    s.camera.center = {0.05, 1.95, 0.0};
    s.lights = {keyLight({-0.6f, 1.0f, 0.7f}), fillLight({6.0f, 4.0f, 5.0f}, 1.1f)};
    s.controls = {
        {"door", "hold the door open at least this far", "deg", 0.0, 110.0, 0.0, 40.0, "Left", "Right"},
        {"shutters", "hold the shutters open at least this far", "deg", 0.0, 150.0, 0.0, 50.0, "Down", "Up"},
        {"smoke", "how fast the smoke rises", "x", 0.2, 2.5, 1.0, 0.5, "PageDown", "PageUp"},
    };
    s.duration = 12.0;

    const Material grass = mat({0.3f, 0.55f, 0.2f}, {0.05f, 0.05f, 0.05f}, 5.0f);
    const Material logs = mat({0.55f, 0.36f, 0.2f}, {0.2f, 0.16f, 0.12f}, 12.0f);
    const Material gableMat = mat({0.78f, 0.6f, 0.36f}, {0.15f, 0.12f, 0.1f}, 10.0f, 0.9f);
    const Material roofMat = mat({0.3f, 0.42f, 0.32f}, {0.4f, 0.4f, 0.4f}, 30.0f);
    const Material trim = mat({0.93f, 0.92f, 0.88f}, {0.3f, 0.3f, 0.3f}, 20.0f);
    const Material brick = mat({0.62f, 0.26f, 0.18f}, {0.15f, 0.1f, 0.1f}, 8.0f);
    const Material capMat = mat({0.35f, 0.35f, 0.37f}, {0.3f, 0.3f, 0.3f}, 20.0f);
    const Material smokeMats[4] = {glassMat({0.62f, 0.62f, 0.66f}, 0.5f, 5.0f), glassMat({0.66f, 0.66f, 0.7f}, 0.42f, 5.0f),
                                   glassMat({0.7f, 0.7f, 0.74f}, 0.34f, 5.0f), glassMat({0.74f, 0.74f, 0.78f}, 0.26f, 5.0f)};
    const Material doorMat = mat({0.45f, 0.28f, 0.14f}, {0.2f, 0.15f, 0.1f}, 15.0f);
    const Material iron = mat({0.15f, 0.15f, 0.16f}, {0.6f, 0.6f, 0.6f}, 60.0f);
    const Material stone = mat({0.55f, 0.55f, 0.52f}, {0.1f, 0.1f, 0.1f}, 5.0f);
    const Material hearth = glow({0.4f, 0.2f, 0.1f}, {0.55f, 0.28f, 0.08f});
    const Material pane = glassMat({0.55f, 0.7f, 0.85f}, 0.45f);
    const Material pane2 = glassMat({0.56f, 0.7f, 0.85f}, 0.45f);
    const Material blue = mat({0.15f, 0.35f, 0.7f}, {0.3f, 0.3f, 0.35f}, 20.0f);
    const Material blue2 = mat({0.16f, 0.36f, 0.7f}, {0.3f, 0.3f, 0.35f}, 20.0f);
    const Material blue3 = mat({0.15f, 0.34f, 0.68f}, {0.3f, 0.3f, 0.35f}, 20.0f);
    const Material blue4 = mat({0.16f, 0.35f, 0.68f}, {0.3f, 0.3f, 0.35f}, 20.0f);
    const Material trim2 = mat({0.92f, 0.92f, 0.88f}, {0.3f, 0.3f, 0.3f}, 20.0f);

    s.root.name = "hut";
    Node& ground = s.root.add(part("ground", moved(disk(0.0f, 7.0f, 48, false, Prim::TriangleFan), T(0, 0, 0)), grass, {}, Submission::DrawArrays));

    // Log walls: front and back logs along x, side logs along z half a row higher (crossed corners).
    const float door0 = 0.45f, door1 = 1.15f, doorH = 1.65f;
    Mesh walls;
    logWall(walls, T(0, 0, kHalfZ), 2 * kHalfX + 0.4f, kLogR, kRows, {{door0, door1, 0.0f, doorH}, {-1.05f, -0.35f, 0.85f, 1.55f}});
    logWall(walls, T(0, 0, -kHalfZ), 2 * kHalfX + 0.4f, kLogR, kRows, {});
    logWall(walls, T(-kHalfX, 0, 0) * R(90, 0, 1, 0), 2 * kHalfZ + 0.3f, kLogR + kPitch / 2, kRows - 1, {{-0.35f, 0.35f, 0.85f, 1.55f}});
    logWall(walls, T(kHalfX, 0, 0) * R(90, 0, 1, 0), 2 * kHalfZ + 0.3f, kLogR + kPitch / 2, kRows - 1, {});
    Node& house = ground.add(part("walls", std::move(walls), logs, {}, Submission::DrawElements));
    const float wallTop = kLogR + kPitch * (kRows - 1) + kLogR;  // 2.02

    // Inside: a plank floor and the glow of the stove on the back wall (seen through door and windows).
    house.add(part("hearth-glow", boxAt({2.6f, 1.8f, 0.05f}, {0, 0.95f, -kHalfZ + 0.14f}), hearth));
    house.add(part("step", boxAt({0.9f, 0.1f, 0.45f}, {(door0 + door1) / 2, 0.05f, kHalfZ + 0.3f}), stone));

    // Gables and roof: the ridge runs along x.
    const float eave = kHalfZ + 0.45f, ridgeY = wallTop + 1.15f;
    Mesh gables;
    for (float x : {-kHalfX - 0.05f, kHalfX + 0.05f})
        add(gables, moved(extrude({{-kHalfZ - 0.12f, wallTop - 0.11f}, {kHalfZ + 0.12f, wallTop - 0.11f}, {0, ridgeY}}, 0.08f), T(x, 0, 0) * R(90, 0, 1, 0)));
    house.add(part("gables", std::move(gables), gableMat));
    const float slope = std::atan2(ridgeY - wallTop - 0.04f, kHalfZ + kLogR), slopeLen = eave / std::cos(slope) + 0.05f;
    Mesh roof;
    for (int side : {-1, 1}) {
        Mesh slab = boxAt({2 * kHalfX + 0.9f, 0.07f, slopeLen}, {0, 0.035f, side * slopeLen / 2});
        add(roof, moved(std::move(slab), T(0, ridgeY, 0) * R(side * float(slope * 180.0 / kPi), 1, 0, 0)));
    }
    Node& roofNode = house.add(part("roof", std::move(roof), roofMat));
    Mesh boards;  // barge boards and the ridge beam
    boards = rod({-kHalfX - 0.45f, ridgeY + 0.07f, 0}, {kHalfX + 0.45f, ridgeY + 0.07f, 0}, 0.06f, 12);
    for (float x : {-kHalfX - 0.46f, kHalfX + 0.46f})
        for (int side : {-1, 1})
            add(boards, moved(boxAt({0.05f, 0.16f, slopeLen}, {0, 0.0f, side * slopeLen / 2}), T(x, ridgeY, 0) * R(side * float(slope * 180.0 / kPi), 1, 0, 0)));
    roofNode.add(part("ridge", std::move(boards), trim));

    // The chimney stands on the back slope; its smoke puffs rise, swell and drift.
    const float chX = 0.7f, chZ = -0.55f;
    Node& chimney = roofNode.add(part("chimney", boxAt({0.42f, 1.3f, 0.42f}, {chX, ridgeY - 0.25f, chZ}), brick));
    chimney.add(part("chimney-cap", boxAt({0.52f, 0.07f, 0.52f}, {chX, ridgeY + 0.43f, chZ}), capMat));
    Mesh cloud = sphere(0.13f, 14, 7, true);
    add(cloud, moved(sphere(0.1f, 14, 7, true), T(0.1f, 0.05f, 0.03f)));
    add(cloud, moved(sphere(0.09f, 14, 7, true), T(-0.07f, 0.07f, -0.05f)));
    for (int k = 0; k < 4; k++) {
        Node& puff = chimney.add(glassy(part("smoke" + std::to_string(k + 1), cloud, smokeMats[k], {Op::translate(chX, ridgeY + 0.5f, chZ)})));
        puff.animate = [k](const EvalContext& c) {
            double u = std::fmod(c.time * c.control("smoke") / 4.0 + k / 4.0, 1.0);
            if (u < 0) u += 1.0;
            const double sc = 0.5 + 1.6 * u;
            return Ops{Op::translate(0.5 * u * u, 1.6 * u, 0.1 * u), Op::scale(sc, sc, sc)};
        };
    }

    // The door: planks with a Z-brace, hinged on its left edge; the ring handle goes with it.
    const float dw = door1 - door0, sill = 0.12f, lh = doorH - sill;
    Mesh leaf = boxAt({dw, lh, 0.05f}, {-dw / 2, lh / 2, 0});
    add(leaf, boxAt({dw - 0.1f, 0.1f, 0.03f}, {-dw / 2, 0.2f, 0.04f}));
    add(leaf, boxAt({dw - 0.1f, 0.1f, 0.03f}, {-dw / 2, lh - 0.2f, 0.04f}));
    add(leaf, moved(boxAt({0.09f, std::hypot(dw - 0.2f, lh - 0.4f), 0.03f}, {0, 0, 0}), T(-dw / 2, lh / 2, 0.04f) * R(float(std::atan2(dw - 0.2f, lh - 0.4f) * 180.0 / kPi), 0, 0, 1)));
    Node& door = house.add(part("door", std::move(leaf), doorMat, {Op::translate(door1, sill, kHalfZ + 0.02)}));
    door.animate = [](const EvalContext& c) {
        const double a = std::max(100.0 * window(c.time, 2.0, 8.0, 12.0), c.control("door"));
        return Ops{Op::rotate(a, 0, 1, 0)};
    };
    door.add(part("door-ring", moved(torus(0.06f, 0.012f, 24, 8, true), T(-dw + 0.12f, 0.85f, 0.07f) * R(90, 1, 0, 0)), iron));
    Mesh frame = boxAt({0.1f, doorH + 0.1f, 0.05f}, {door0 - 0.05f, (doorH + 0.1f) / 2, kHalfZ + kLogR + 0.02f});
    add(frame, boxAt({0.1f, doorH + 0.1f, 0.05f}, {door1 + 0.05f, (doorH + 0.1f) / 2, kHalfZ + kLogR + 0.02f}));
    add(frame, boxAt({dw + 0.3f, 0.12f, 0.05f}, {(door0 + door1) / 2, doorH + 0.06f, kHalfZ + kLogR + 0.02f}));
    house.add(part("door-frame", std::move(frame), trim2));

    // Windows: one in the front wall, one in the left wall.
    house.add(windowUnit("window-front", {Op::translate(-0.7, 1.2, kHalfZ)}, 0.62f, 0.62f, trim, pane, blue, blue2));
    house.add(windowUnit("window-side", {Op::translate(-kHalfX, 1.2, 0), Op::rotate(-90, 0, 1, 0)}, 0.62f, 0.62f, mat({0.9f, 0.9f, 0.86f}, {0.3f, 0.3f, 0.3f}, 20.0f), pane2, blue3, blue4));
    return s;
}

}  // namespace lockstep::core::models
