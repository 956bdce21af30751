// voxface run under Rhubarb Lip Sync's name: a link (or copy) named `rhubarb` or `rhubarb.exe`
// takes Rhubarb 1.14's command line as Rhubarb's own parser (TCLAP, rhubarb/src/rhubarb/main.cpp)
// reads it, so the Blender, After Effects, Spine and Godot integrations that run `rhubarb` run
// voxface unchanged (docs/lipsync.md): every option its documentation lists, a value in the same
// argument as its flag ("-r pocketSphinx", as some wrappers pass them), options after the input
// file, `--version` answering "Rhubarb Lip Sync version 1.14.0" (then a line naming voxface),
// and Rhubarb's exit statuses: 0, or 1 for any failure, a command-line mistake included. With
// --machineReadable every stderr line is JSON, a command-line mistake's too.
#pragma once

#include <optional>
#include <string>

namespace vox::cli {

// The exit status of the run when argv[0] names Rhubarb; nullopt for voxface's own command line.
std::optional<int> RunAsRhubarb(int argc, char** argv);

// The failure event's reason for a command-line mistake ("Invalid command line: PROBLEM."),
// Rhubarb's words for it, here with the problem named (`voxface lipsync` reports the same).
std::string InvalidCommandLine(std::string problem);

}  // namespace vox::cli
