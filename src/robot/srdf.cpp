#include "robot/srdf.hpp"

#include <fmt/format.h>
#include <tinyxml.h>

#include "io/read_file.hpp"

namespace wearplace {

std::vector<DisabledCollision> parse_srdf_disabled_collisions(const std::string& xml, const std::string& source) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str(), nullptr, TIXML_ENCODING_UTF8);
  if (doc.Error())
    throw InputError(Problem{{source, doc.ErrorRow(), doc.ErrorCol(), ""}, fmt::format("not a valid SRDF: {}", doc.ErrorDesc()),
                             "give the .srdf file of the robot's MoveIt configuration (config/NAME.srdf); an .srdf.xacro "
                             "must be expanded first"});
  const TiXmlElement* root = doc.RootElement();
  if (root == nullptr || std::string(root->Value()) != "robot")
    throw InputError(Problem{{source, root ? root->Row() : 0, 0, ""},
                             fmt::format("the SRDF's root element is <{}>, not <robot>", root ? root->Value() : ""),
                             "give the .srdf file of the robot's MoveIt configuration"});
  std::vector<DisabledCollision> out;
  std::vector<Problem> problems;
  for (const TiXmlElement* e = root->FirstChildElement("disable_collisions"); e; e = e->NextSiblingElement("disable_collisions")) {
    DisabledCollision d;
    d.where = {source, e->Row(), e->Column(), "disable_collisions"};
    const char* l1 = e->Attribute("link1");
    const char* l2 = e->Attribute("link2");
    const char* reason = e->Attribute("reason");
    if (l1 == nullptr || l2 == nullptr || *l1 == '\0' || *l2 == '\0') {
      problems.push_back({d.where, "<disable_collisions> without link1 or link2", "give both links: <disable_collisions link1=\"A\" link2=\"B\" reason=\"Never\"/>"});
      continue;
    }
    d.link1 = l1;
    d.link2 = l2;
    d.reason = reason ? reason : "";
    out.push_back(std::move(d));
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  return out;
}

std::vector<DisabledCollision> load_srdf_disabled_collisions(const std::string& file) {
  io::check_input_file(file);
  const std::optional<std::string> xml = io::read_file(file);
  if (!xml)
    throw InputError(Problem{{file, 0, 0, ""}, "the SRDF could not be read", "check the path given as robot.srdf (relative paths "
                             "are from the study's folder); MoveIt configurations keep it as config/NAME.srdf"});
  return parse_srdf_disabled_collisions(*xml, file);
}

}  // namespace wearplace
