#include "core/robot/urdf_structure.h"

#include <tinyxml.h>

#include <map>
#include <set>
#include <string>

#include "absl/strings/str_cat.h"
#include "core/robot/urdf_numbers.h"
#include "text/quote.h"

namespace foothold::robot {
namespace {

struct JointRef {
  std::string name, parent, child;
};

absl::Status Invalid(const std::string& m) { return absl::InvalidArgumentError(m); }

// The <link> names, each once.
absl::StatusOr<std::set<std::string>> LinkNames(const TiXmlElement& robot) {
  std::set<std::string> links;
  for (const TiXmlElement* e = robot.FirstChildElement("link"); e != nullptr;
       e = e->NextSiblingElement("link")) {
    const char* n = e->Attribute("name");
    if (n == nullptr) return Invalid("malformed URDF: a <link> has no name");
    if (!links.insert(n).second)
      return Invalid(absl::StrCat("URDF link ", QuoteText(n), " is defined twice"));
  }
  return links;
}

// One <joint> named `name`: a parent and a child link that exist.
absl::StatusOr<JointRef> ReadJoint(const TiXmlElement& e, const std::string& name,
                                   const std::set<std::string>& links) {
  JointRef j;
  j.name = name;
  const TiXmlElement* p = e.FirstChildElement("parent");
  const TiXmlElement* c = e.FirstChildElement("child");
  if (p == nullptr || p->Attribute("link") == nullptr || c == nullptr ||
      c->Attribute("link") == nullptr) {
    return Invalid(absl::StrCat("malformed URDF: joint ", QuoteText(j.name),
                                " needs <parent link=...> and <child link=...>"));
  }
  j.parent = p->Attribute("link");
  j.child = c->Attribute("link");
  for (const std::string* l : {&j.parent, &j.child}) {
    if (links.count(*l) == 0) {
      return Invalid(absl::StrCat("URDF joint ", QuoteText(j.name), " refers to link ",
                                  QuoteText(*l), ", which does not exist"));
    }
  }
  return j;
}

// Every <joint>, each name once; at least one (and at least one link).
absl::StatusOr<std::vector<JointRef>> ReadJoints(const TiXmlElement& robot,
                                                 const std::set<std::string>& links,
                                                 const std::string& robot_name) {
  std::vector<JointRef> joints;
  std::set<std::string> names;
  for (const TiXmlElement* e = robot.FirstChildElement("joint"); e != nullptr;
       e = e->NextSiblingElement("joint")) {
    const char* n = e->Attribute("name");
    if (n == nullptr) return Invalid("malformed URDF: a <joint> has no name");
    if (!names.insert(n).second) {
      return Invalid(absl::StrCat("URDF joint ", QuoteText(n), " is defined twice"));
    }
    absl::StatusOr<JointRef> j = ReadJoint(*e, n, links);
    if (!j.ok()) return j.status();
    joints.push_back(*std::move(j));
  }
  if (links.empty()) return Invalid("URDF has no links");
  if (joints.empty())
    return Invalid(absl::StrCat("robot ", QuoteText(robot_name), " has no joints"));
  return joints;
}

// The joints indexed both ways: each link the child of at most one joint and the parent of at
// most one (a chain: no branch, no self-loop).
struct ChainLinks {
  std::map<std::string, const JointRef*> parent_joint;  // child link -> joint
  std::map<std::string, const JointRef*> child_joint;   // parent link -> joint
};

absl::StatusOr<ChainLinks> IndexJoints(const std::vector<JointRef>& joints) {
  ChainLinks index;
  for (const JointRef& j : joints) {
    if (j.parent == j.child) {
      return Invalid(absl::StrCat("URDF joint ", QuoteText(j.name), " connects link ",
                                  QuoteText(j.parent), " to itself (a cycle)"));
    }
    auto [it, fresh] = index.parent_joint.emplace(j.child, &j);
    if (!fresh) {
      return Invalid(absl::StrCat("link ", QuoteText(j.child), " is the child of both joints ",
                                  QuoteText(it->second->name), " and ", QuoteText(j.name),
                                  ": the links form a cycle or are not a chain"));
    }
    auto [it2, fresh2] = index.child_joint.emplace(j.parent, &j);
    if (!fresh2) {
      return Invalid(absl::StrCat("not a chain: link ", QuoteText(j.parent),
                                  " has two child joints, ", QuoteText(it2->second->name), " and ",
                                  QuoteText(j.name)));
    }
  }
  return index;
}

// The one link that is no joint's child.
absl::StatusOr<std::string> Root(const std::set<std::string>& links, const ChainLinks& index) {
  std::vector<std::string> roots;
  for (const std::string& l : links) {
    if (index.parent_joint.count(l) == 0) roots.push_back(l);
  }
  if (roots.empty()) return Invalid("the URDF joints form a cycle: no link is the root");
  if (roots.size() > 1) {
    return Invalid(absl::StrCat("not one chain: links ", QuoteText(roots[0]), " and ",
                                QuoteText(roots[1]), " both have no parent joint"));
  }
  return roots[0];
}

// Walks the chain from the root into `chain`; with one parent per link and one root, a link
// left unvisited lies on a cycle.
absl::Status WalkChain(const std::set<std::string>& links, const ChainLinks& index,
                       const std::string& root, UrdfChain& chain) {
  std::string link = root;
  chain.links.push_back(link);
  for (auto it = index.child_joint.find(link); it != index.child_joint.end();
       it = index.child_joint.find(link)) {
    chain.joints.push_back(it->second->name);
    link = it->second->child;
    chain.links.push_back(link);
    if (chain.links.size() > links.size()) break;
  }
  if (chain.links.size() == links.size()) return absl::OkStatus();
  for (const std::string& l : links) {
    bool seen = false;
    for (const std::string& c : chain.links) seen = seen || c == l;
    if (!seen) {
      return Invalid(absl::StrCat("the URDF joints form a cycle through link ", QuoteText(l),
                                  ", which is not reachable from the root ", QuoteText(root)));
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<UrdfChain> CheckUrdfChain(std::string_view urdf_xml) {
  TiXmlDocument doc;
  doc.Parse(std::string(urdf_xml).c_str());
  if (doc.Error()) {
    return Invalid(
        absl::StrCat("malformed URDF: ", doc.ErrorDesc(), " (line ", doc.ErrorRow(), ")"));
  }
  const TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr || std::string(robot->Value()) != "robot") {
    return Invalid("malformed URDF: the root element must be <robot>");
  }
  if (absl::Status numbers = CheckUrdfNumbers(*robot); !numbers.ok()) return numbers;
  UrdfChain chain;
  if (const char* n = robot->Attribute("name")) chain.robot_name = n;
  absl::StatusOr<std::set<std::string>> links = LinkNames(*robot);
  if (!links.ok()) return links.status();
  absl::StatusOr<std::vector<JointRef>> joints = ReadJoints(*robot, *links, chain.robot_name);
  if (!joints.ok()) return joints.status();
  absl::StatusOr<ChainLinks> index = IndexJoints(*joints);
  if (!index.ok()) return index.status();
  absl::StatusOr<std::string> root = Root(*links, *index);
  if (!root.ok()) return root.status();
  if (absl::Status walked = WalkChain(*links, *index, *root, chain); !walked.ok()) return walked;
  return chain;
}

}  // namespace foothold::robot
