#include "grasp/preload_quality.h"

#include <glpk.h>

#include <algorithm>
#include <memory>

namespace wg::grasp {

double PreloadWrenchQuality(const ContactSet& set, const std::vector<double>& preload,
                            const core::Wrench& w_ext) {
  std::vector<int> group(set.contacts.size());
  for (size_t i = 0; i < group.size(); ++i) group[i] = int(i);
  return GroupBoundedWrenchQuality(set, group, preload, w_ext);
}

double GroupBoundedWrenchQuality(const ContactSet& set, const std::vector<int>& group,
                                 const std::vector<double>& bound, const core::Wrench& w_ext) {
  if (set.contacts.empty() || group.size() != set.contacts.size()) return 0;
  for (const int g : group)
    if (g < 0 || g >= int(bound.size())) return 0;
  ContactParams params = set.params;
  params.model = ContactModel::kSoftFinger;
  std::vector<WrenchMatrix> prims;
  for (const Contact& c : set.contacts) {
    prims.push_back(PrimitiveWrenches(c, params, set.com));
    if (prims.back().cols() == 0) return 0;
  }
  const int n_contacts = int(prims.size()), n_groups = int(bound.size());
  const std::unique_ptr<glp_prob, void (*)(glp_prob*)> lp(glp_create_prob(), glp_delete_prob);
  glp_set_obj_dir(lp.get(), GLP_MAX);
  glp_add_rows(lp.get(), 6 + n_groups);
  for (int r = 1; r <= 6; ++r) glp_set_row_bnds(lp.get(), r, GLP_FX, 0, 0);
  for (int k = 0; k < n_groups; ++k)
    glp_set_row_bnds(lp.get(), 7 + k, GLP_UP, 0, std::max(0.0, bound[k]));
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0};
  int col = 0;
  auto add_column = [&](const core::Wrench& w, int contact_row, double objective, double hi) {
    ++col;
    glp_add_cols(lp.get(), 1);
    glp_set_col_bnds(lp.get(), col, hi > 0 ? GLP_DB : GLP_LO, 0, hi);
    glp_set_obj_coef(lp.get(), col, objective);
    for (int r = 0; r < 6; ++r) {
      ia.push_back(r + 1);
      ja.push_back(col);
      ar.push_back(w(r));
    }
    if (contact_row > 0) {
      ia.push_back(contact_row);
      ja.push_back(col);
      ar.push_back(1);
    }
  };
  add_column(w_ext, 0, 1, kPreloadQualityCap);  // k
  for (int i = 0; i < n_contacts; ++i)
    for (int e = 0; e < prims[i].cols(); ++e) add_column(prims[i].col(e), 7 + group[i], 0, 0);
  glp_load_matrix(lp.get(), int(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_smcp smcp;
  glp_init_smcp(&smcp);
  smcp.msg_lev = GLP_MSG_OFF;
  smcp.presolve = GLP_OFF;
  if (glp_simplex(lp.get(), &smcp) != 0 || glp_get_status(lp.get()) != GLP_OPT) return 0;
  return std::clamp(glp_get_obj_val(lp.get()), 0.0, kPreloadQualityCap);
}

double PreloadMinQuality(const ContactSet& set, const std::vector<double>& preload,
                         const WrenchMatrix& W) {
  double k = kPreloadQualityCap;
  for (int j = 0; j < W.cols(); ++j) k = std::min(k, PreloadWrenchQuality(set, preload, W.col(j)));
  return k;
}

double GroupBoundedMinQuality(const ContactSet& set, const std::vector<int>& group,
                              const std::vector<double>& bound, const WrenchMatrix& W) {
  double k = kPreloadQualityCap;
  for (int j = 0; j < W.cols(); ++j)
    k = std::min(k, GroupBoundedWrenchQuality(set, group, bound, W.col(j)));
  return k;
}

}  // namespace wg::grasp
