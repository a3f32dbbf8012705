// SPDX-License-Identifier: MIT
// Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty.hpp: penalty normal force, incremental shear
// spring and Coulomb friction with cohesion, with persistent shear history; 2D, per unit
// thickness, SI.
#pragma once

#include <map>
#include <tuple>
#include <utility>
#include <vector>

#include "contact/contact_phys.hpp"
#include "contact/vertex_edge_geom.hpp"

namespace capnmm {

/// Status of a contact (seed paper, Eqs. 5-7).
enum class ContactState { Open, Locked, Sliding };

/// Identity of a contact: (vertex body, vertex index, edge body, edge index).
struct ContactKey {
  int vertexBody = 0, vertexIndex = 0, edgeBody = 0, edgeIndex = 0;
  bool operator<(const ContactKey& o) const {
    return std::tie(vertexBody, vertexIndex, edgeBody, edgeIndex) <
           std::tie(o.vertexBody, o.vertexIndex, o.edgeBody, o.edgeIndex);
  }
  static ContactKey of(const VertexEdgeGeom& g) {
    return {g.vertexBody, g.vertexIndex, g.edgeBody, g.edgeIndex};
  }
};

/// Persistent state of one closed contact.
struct ShearHistory {
  Real shearForce = 0;          ///< Fs along the edge tangent, on the vertex body [N/m]
  Real tangentialPosition = 0;  ///< tangent . (vertex - edge start) at the last step [m]
  Real slip = 0;                ///< accumulated |slip| [m]
  Real slipWork = 0;            ///< accumulated sum |Fs| |d slip| [J/m]
  ContactState state = ContactState::Locked;
};

/// The result of one contact for one step.
struct ContactForce {
  ContactKey key;
  ContactState state = ContactState::Open;
  Real normalForce = 0;          ///< Fn = kn (-w) >= 0 [N/m]
  Real shearForce = 0;           ///< Fs along geom.tangent, on the vertex body [N/m]
  Real slipIncrement = 0;        ///< |slip| this step [m]
  Vec2 point{0, 0};              ///< where both forces act [m]
  Vec2 forceOnVertexBody{0, 0};  ///< Fn normal + Fs tangent [N/m]
  Vec2 forceOnEdgeBody{0, 0};    ///< minus forceOnVertexBody [N/m]
};

/// Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty: w >= 0 open (forces 0, history erased);
/// else Fn = kn (-w), trial Fs = Fs_old - ks ds (ds = change of tangentialPosition since the
/// last step), locked if |Fs| <= c*length + Fn tan(phi), else sliding with Fs on that limit.
class Law2_VertexEdgeGeom_ContactPhys_CoulombPenalty {
 public:
  /// One contact, one step; updates its history. Throws InputError for bad phys fields.
  ContactForce apply(const VertexEdgeGeom& geom, const ContactPhys& phys);
  /// All contacts of one step; histories of contacts not in `geoms` are erased.
  std::vector<ContactForce> applyAll(const std::vector<VertexEdgeGeom>& geoms,
                                     const ContactPhys& phys);
  /// Same, with phys[k] for geoms[k] (several material pairs); sizes must match.
  std::vector<ContactForce> applyAll(const std::vector<VertexEdgeGeom>& geoms,
                                     const std::vector<ContactPhys>& phys);

  /// History of a closed contact, or nullptr.
  const ShearHistory* history(const ContactKey& key) const;
  std::size_t historySize() const { return history_.size(); }
  /// Slip work of all contacts since construction, closed or not [J/m].
  Real totalSlipWork() const { return slipWork_; }
  /// Every closed contact's history (for checkpoints).
  std::map<ContactKey, ShearHistory> histories() const {
    std::map<ContactKey, ShearHistory> out;
    for (const auto& [key, entry] : history_) out.emplace(key, entry.history);
    return out;
  }
  /// Replaces the histories and the slip work (restoring a checkpoint).
  void restore(const std::map<ContactKey, ShearHistory>& histories, Real slipWork) {
    history_.clear();
    for (const auto& [key, h] : histories) history_[key] = Entry{h, pass_};
    slipWork_ = slipWork;
  }

 private:
  struct Entry {
    ShearHistory history;
    unsigned long pass = 0;  // the applyAll call that last applied this contact
  };
  std::map<ContactKey, Entry> history_;
  unsigned long pass_ = 0;  // applyAll calls so far
  Real slipWork_ = 0;
};

}  // namespace capnmm
