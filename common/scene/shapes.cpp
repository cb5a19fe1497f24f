#include "scene/shapes.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace sandbox::scene {

glm::mat4 Sphere::model() const {
    return glm::scale(glm::translate(glm::mat4(1.0f), centre), glm::vec3(radius));
}

glm::mat4 Quad::model() const {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), centre);
    m = glm::rotate(m, glm::radians(tiltDegrees), glm::vec3(1.0f, 0.0f, 0.0f));
    return glm::scale(m, glm::vec3(size.x, 1.0f, size.y));
}

glm::vec3 Quad::normal() const {
    const float tilt = glm::radians(tiltDegrees);
    return {0.0f, std::cos(tilt), std::sin(tilt)};
}

glm::mat3 normalMatrix(const glm::mat4& model) { return glm::transpose(glm::inverse(glm::mat3(model))); }

}  // namespace sandbox::scene
