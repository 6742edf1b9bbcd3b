// bench/workloads.h — the scenes `lockstep bench` measures, built in code and named so that a child
// process can rebuild exactly the same one from its name.
//
// Names (group/name):
//   model/NAME               a built-in model (core/models.h) evaluated at t = kModelTime, 512x512
//   floor/WxH                an empty Frame (no draws) at WxH: draw() = clear + wait, + readback()
//   tris/SIZE/N              N separate lit triangles (one mesh, one draw) of SIZE small|medium|large
//                            (legs of 4, 16, 64 px: 8, 128, 2048 px² each at 512x512), spread over
//                            the view with random depths (fixed seed)
//   nodes/N                  N nodes, each a lit box of 12 triangles (one shared mesh), N draws
//   res/WxH                  the dump truck (heaviest model) at WxH
//   lights/N                 64 spheres (16x16 segments) with N positional lights (0 = lighting on, none enabled)
//   fill/KIND/N              N full-view quads stacked back to front: KIND opaque | blend | alpha
//   raster/WORKLOAD          the same triangles as WORKLOAD pre-transformed to eye space, lighting off,
//                            no normals or colours, one draw (the minimal-pipeline raster bound)
// Every workload but raster/* is a Scene evaluated by core::evaluate each repetition; raster/*
// keeps one prepared Frame.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/frame.h"
#include "core/scene.h"
#include "core/status.h"

namespace lockstep::bench {

constexpr double kModelTime = 1.0;  // seconds into each model's animation
constexpr int kSize = 512;          // attachment size of every workload but floor/* and res/*

struct WorkloadInfo {
    std::string name;    // "tris/small/1000"
    std::string group;   // "model", "floor", "tris", "nodes", "res", "lights", "fill", "raster"
    std::string series;  // the curve it belongs to: "tris/small", "fill/blend", "res", ...
    double x = 0;        // its position on that curve: triangles, nodes, pixels, lights, layers
    int width = kSize, height = kSize;
};

// A workload ready to time: either a Scene (evaluated every repetition) or a fixed Frame.
struct Workload {
    WorkloadInfo info;
    std::unique_ptr<core::Scene> scene;  // null for raster/*
    double time = kModelTime;
    core::Frame fixed;                   // raster/*: the prepared frame
    core::Frame evaluate() const;        // the Frame of one repetition
};

// Parses a name and builds its workload (raster/X builds X, evaluates it once and flattens it).
core::Status buildWorkload(const std::string& name, Workload& out);

// The names measured by a full run and by --quick, in order.
std::vector<std::string> defaultWorkloads(bool quick);
// Names of one group or series prefix from the defaults ("model", "tris", "nodes", ...).
std::vector<std::string> sweepGroups();

// Triangles and pixels a frame asks for: filled triangles after decomposition of every polygon
// primitive (points and lines are not counted); pixels = width * height.
struct FrameCounts {
    double triangles = 0;
    double draws = 0;
    double pixels = 0;
};
FrameCounts countFrame(const core::Frame& f);

// The minimal pipeline of a frame: every filled triangle in eye space, one draw, lighting off.
core::Frame rasterBound(const core::Frame& f);

}  // namespace lockstep::bench
