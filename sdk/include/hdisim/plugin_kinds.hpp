// The plugin kinds, one line each: the one list that the SDK's kind names
// (hdisim::kind::slip ...), the framework's plugin registry, its config schema (one
// section per kind), SliderCase (one member per kind) and the generated docs are made
// from. Adding a kind is adding its interface header, its #include below and one
// line in the table (see
// docs/architecture-parameters.md, "Adding a plugin kind").
//
// X(name, Interface, noun, default model, doc):
//   name       the kind as configs spell it (`[slip] model = ...`) and PluginInfo::kind;
//              also the SliderCase member;
//   Interface  the SDK interface its plugins implement (hdisim::Interface);
//   noun       for messages ("slip model");
//   default    the model used when the config names none, or nullptr: the physics is
//              off unless a model is chosen;
//   doc        one line on the config section.
#pragma once

// The kinds' interfaces, so that the table names complete types wherever it is expanded.
#include "hdisim/adhesion_model.hpp"
#include "hdisim/contact_model.hpp"
#include "hdisim/disk_profile.hpp"
#include "hdisim/friction_law.hpp"
#include "hdisim/slip_model.hpp"
#include "hdisim/suspension_model.hpp"

#define HDISIM_PLUGIN_KINDS(X)                                                                                      \
  X(slip, SlipModel, "slip model", "fukui_kaneko", "Rarefaction (slip) model of the Reynolds equation's flow factor.") \
  X(suspension, SuspensionModel, "suspension model", "linear",                                                      \
    "Suspension: static preload and torques, springs and dampers.")                                                \
  X(contact, ContactModel, "contact model", nullptr, "Slider-disk contact pressure. Off unless a model is chosen.") \
  X(adhesion, AdhesionModel, "adhesion model", nullptr,                                                             \
    "Intermolecular adhesion pressure. Off unless a model is chosen.")                                             \
  X(friction, FrictionLaw, "friction law", nullptr, "Friction traction in contact. Off unless a model is chosen.")  \
  X(disk_profile, DiskProfile, "disk profile", nullptr,                                                             \
    "Disk surface profile under the slider (a synthetic random track, a measured one). Flat disk unless a model "  \
    "is chosen.")
