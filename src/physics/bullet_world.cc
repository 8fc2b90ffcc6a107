#include "physics/bullet_world.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <variant>

#include "mesh/mesh_query.h"

namespace snookie::physics {
namespace {

btVector3 to_bt(const math::Vec3& v) { return {v.x(), v.y(), v.z()}; }
math::Vec3 from_bt(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btQuaternion to_bt(const math::Quat& q) { return {q.x(), q.y(), q.z(), q.w()}; }
math::Quat from_bt(const btQuaternion& q) { return {q.w(), q.x(), q.y(), q.z()}; }

// A wall farther than this from the hull is not handed to Bullet's narrow phase: an infinite
// plane overlaps every bounding box, so the broad phase cannot cull it. Far above Bullet's
// contact-breaking threshold (0.02 m), so no stale contact point survives the skip.
constexpr double kWallSkipDistance = 0.25;  // [m]
// An obstacle joins Bullet's world when its bounding sphere comes within this (plus the hull's
// radius and twice its travel per step) of the capsule's axis, and leaves it kLeaveSlack
// farther out: far beyond Bullet's contact reach (about 2 cm here) [m].
constexpr double kEnterMargin = 0.25, kLeaveSlack = 0.25;

// A contact point this close counts as touching [m].
constexpr double kTouchTolerance = 1e-6;

// userIndex2 of a wall's collision object: 1 while it is far from the hull.
constexpr int kFarWall = 1;

// Bullet's manifold result lets every new contact point replace the kept point nearest to it
// when the two lie within the contact-breaking threshold (about 7 mm on the hull), however
// deep each is. Against a mesh of triangles smaller than that, the triangles near the deepest
// point each add their own closest point, the last one processed wins, and the deepest point
// can be lost: a sheet of 4 mm triangles 1 mm into the nose left the manifold (and so the
// solver and the collision outcome) with no penetrating point at all. This result keeps
// Bullet's rules (the deepest point and the largest area when the four places are full) but
// lets a point added in the same pass be replaced only by a deeper one; points kept from the
// previous step are still replaced by fresh ones, as Bullet does.
class DeepestPointResult : public btManifoldResult {
 public:
  using btManifoldResult::btManifoldResult;

  void addContactPoint(const btVector3& normal_on_b, const btVector3& point_on_b,
                       btScalar depth) override {
    if (depth > m_manifoldPtr->getContactBreakingThreshold()) return;
    // The kept point Bullet would replace: the nearest one on body A, in A's frame, as
    // btManifoldResult::addContactPoint computes it.
    const bool swapped = m_manifoldPtr->getBody0() != m_body0Wrap->getCollisionObject();
    const btCollisionObjectWrapper* a = swapped ? m_body1Wrap : m_body0Wrap;
    const btVector3 point_on_a = point_on_b + normal_on_b * depth;
    const btManifoldPoint probe(a->getCollisionObject()->getWorldTransform().invXform(point_on_a),
                                btVector3(0, 0, 0), normal_on_b, depth);
    unsigned& fresh = fresh_mask(m_manifoldPtr);
    const int nearest = m_manifoldPtr->getCacheEntry(probe);
    if (nearest >= 0 && (fresh >> nearest & 1u) &&
        m_manifoldPtr->getContactPoint(nearest).getDistance() <= depth) {
      return;
    }
    btManifoldResult::addContactPoint(normal_on_b, point_on_b, depth);
    for (int i = 0; i < m_manifoldPtr->getNumContacts(); ++i) {
      const btManifoldPoint& p = m_manifoldPtr->getContactPoint(i);
      if (p.getDistance() == depth && p.m_positionWorldOnB == point_on_b) fresh |= 1u << i;
    }
  }

 private:
  // Which of a manifold's places hold a point added in this pass. A compound hull has a
  // manifold for each child, so a pass may fill more than one; past kManifolds, a manifold's
  // points count as old and Bullet's rule applies.
  unsigned& fresh_mask(const btPersistentManifold* m) {
    for (int i = 0; i < used_; ++i) {
      if (manifolds_[i] == m) return masks_[i];
    }
    if (used_ == kManifolds) {
      spare_ = 0;
      return spare_;
    }
    manifolds_[used_] = m;
    masks_[used_] = 0;
    return masks_[used_++];
  }
  static constexpr int kManifolds = 4;
  std::array<const btPersistentManifold*, kManifolds> manifolds_{};
  std::array<unsigned, kManifolds> masks_{};
  unsigned spare_ = 0;
  int used_ = 0;
};

// Bullet tests a convex shape only against the triangles of a mesh that overlap the shape's
// bounding box, while against a convex obstacle it reports points up to the contact-breaking
// threshold ahead (speculative contacts, which stop the hull at the surface). A mesh triangle
// thus came into view only once the box reached it: head-on into an icosphere of 5 mm
// triangles, 0.36 mm before the surface, and one 0.55 mm step later the hull was 0.19 mm
// inside. The hull's box reaches `reach` further on every side, so that triangles within the
// threshold are tested, as convex obstacles are.
class ReachingCapsule : public btCapsuleShapeX {
 public:
  ReachingCapsule(double radius, double height, double reach)
      : btCapsuleShapeX(radius, height), reach_(reach) {}
  void getAabb(const btTransform& t, btVector3& aabb_min, btVector3& aabb_max) const override {
    btCapsuleShapeX::getAabb(t, aabb_min, aabb_max);
    aabb_min -= btVector3(reach_, reach_, reach_);
    aabb_max += btVector3(reach_, reach_, reach_);
  }

 private:
  double reach_;
};

// Bullet's default near callback (discrete dispatch) with two changes: walls far from the hull
// are skipped, and contact points go through DeepestPointResult.
void near_callback(btBroadphasePair& pair, btCollisionDispatcher& dispatcher,
                   const btDispatcherInfo& info) {
  const auto* a = static_cast<const btCollisionObject*>(pair.m_pProxy0->m_clientObject);
  const auto* b = static_cast<const btCollisionObject*>(pair.m_pProxy1->m_clientObject);
  if (a->getUserIndex2() == kFarWall || b->getUserIndex2() == kFarWall) return;
  if (info.m_dispatchFunc != btDispatcherInfo::DISPATCH_DISCRETE) {
    btCollisionDispatcher::defaultNearCallback(pair, dispatcher, info);
    return;
  }
  if (!dispatcher.needsCollision(a, b)) return;
  const btCollisionObjectWrapper wa(nullptr, a->getCollisionShape(), a, a->getWorldTransform(), -1,
                                    -1);
  const btCollisionObjectWrapper wb(nullptr, b->getCollisionShape(), b, b->getWorldTransform(), -1,
                                    -1);
  if (!pair.m_algorithm)
    pair.m_algorithm = dispatcher.findAlgorithm(&wa, &wb, nullptr, BT_CONTACT_POINT_ALGORITHMS);
  if (!pair.m_algorithm) return;
  DeepestPointResult result(&wa, &wb);
  pair.m_algorithm->processCollision(&wa, &wb, info, &result);
}

// One hull among static obstacles has a handful of overlapping pairs. Bullet's default pools
// (4096 manifolds and collision algorithms) are cleared at construction, about a tenth of a
// 15 s closed-loop run; past a pool's size Bullet allocates from the heap, so small pools only
// cost speed if a world ever needs more.
btDefaultCollisionConstructionInfo small_pools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 64;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 64;
  return info;
}

}  // namespace

struct BulletWorld::Impl {
  btDefaultCollisionConfiguration config{small_pools()};
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  // Triangle meshes: Bullet reads the vertices and indices in place, so the meshes (shared with
  // the Model) and the index arrays describing them outlive the shapes (declared first, destroyed
  // last).
  std::vector<std::shared_ptr<const mesh::MeshQuery>> meshes;
  std::vector<std::unique_ptr<btTriangleIndexVertexArray>> mesh_arrays;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> obstacles;
  std::unique_ptr<btDefaultMotionState> motion_state;
  std::unique_ptr<btRigidBody> hull;
  math::Mat3 inertia_B = math::Mat3::Zero();  // the diagonal inertia Bullet holds [kg m²]
  double mass = 0;
  math::Vec3 force_W = math::Vec3::Zero();
  math::Vec3 torque_W = math::Vec3::Zero();
  std::vector<ContactPoint> contacts;
  struct WallRef {
    btCollisionObject* object;
    math::Vec3 point, normal;
  };
  std::vector<WallRef> walls;
  double hull_half_segment = 0, hull_radius = 0;  // capsule: half cylinder length, radius [m]
  // Which obstacles Bullet holds. With the model's index, only those near the hull (and every
  // unbounded one): each step adds those whose bounds come within `enter` of the capsule and
  // removes those beyond `enter` + kLeaveSlack, so that Bullet's per-object passes (activation,
  // bounding boxes, islands) cost nothing for far obstacles. Without an index, all of them.
  const model::Model* model = nullptr;
  bool near_only = false;
  std::vector<char> in_world;  // per obstacle
  std::vector<int> members, candidates;
  std::vector<char> is_candidate;  // per obstacle, set only while update_members runs
  bool updated = false;            // members chosen at least once
  math::Vec3 last_a = math::Vec3::Zero(), last_b = math::Vec3::Zero();  // the axis then [m]

  void add_to_world(size_t i) {
    world.addCollisionObject(obstacles[i].get(), btBroadphaseProxy::StaticFilter,
                             btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
    in_world[i] = 1;
  }

  // Keeps the near obstacles in Bullet for a step of dt with the hull's present motion.
  void update_members(double dt) {
    if (!near_only) return;
    const btTransform& t = hull->getCenterOfMassTransform();
    const math::Mat3 r = from_bt(t.getRotation()).toRotationMatrix();
    const math::Vec3 centre = from_bt(t.getOrigin()) + r * r_GB, axis = r.col(0);
    const math::Vec3 a = centre - hull_half_segment * axis, b = centre + hull_half_segment * axis;
    // Chosen again once the axis has moved a quarter of the margin: till then every obstacle
    // left out stays more than 3/4 of it away, far beyond Bullet's reach.
    const double moved = std::max((a - last_a).norm(), (b - last_b).norm());
    if (updated && moved < 0.25 * kEnterMargin) return;
    updated = true;
    last_a = a;
    last_b = b;
    // Farther than any point of the hull moves in two steps, plus Bullet's contact reach.
    const double travel = from_bt(hull->getLinearVelocity()).norm() * dt +
                          from_bt(hull->getAngularVelocity()).norm() *
                              (hull_half_segment + hull_radius + r_GB.norm()) * dt;
    const double enter = hull_radius + kEnterMargin + 2 * travel;
    model::obstacles_near(*model, a, b, enter + kLeaveSlack, candidates);
    if (is_candidate.size() != obstacles.size()) is_candidate.assign(obstacles.size(), 0);
    for (const int i : candidates) is_candidate[static_cast<size_t>(i)] = 1;
    // Out: members no longer among the candidates.
    size_t kept = 0;
    for (const int i : members) {
      if (is_candidate[static_cast<size_t>(i)]) {
        members[kept++] = i;
      } else {
        world.removeCollisionObject(obstacles[static_cast<size_t>(i)].get());
        in_world[static_cast<size_t>(i)] = 0;
      }
    }
    members.resize(kept);
    for (const int i : candidates) is_candidate[static_cast<size_t>(i)] = 0;
    // In: those within `enter`, in increasing order.
    model::obstacles_near(*model, a, b, enter, candidates);
    bool added = false;
    for (const int i : candidates) {
      if (in_world[static_cast<size_t>(i)]) continue;
      add_to_world(static_cast<size_t>(i));
      members.push_back(i);
      added = true;
    }
    if (added) std::sort(members.begin(), members.end());
  }
  math::Vec3 r_GB = math::Vec3::Zero();  // capsule centre relative to G, body axes [m]

  // Marks the walls that are far from the capsule (the segment swept by a sphere of radius a).
  void mark_far_walls() {
    const btTransform& t = hull->getCenterOfMassTransform();
    const math::Mat3 r = from_bt(t.getRotation()).toRotationMatrix();
    const math::Vec3 centre = from_bt(t.getOrigin()) + r * r_GB;
    const math::Vec3 axis = r.col(0);
    for (WallRef& w : walls) {
      const double d = w.normal.dot(centre - w.point) -
                       hull_half_segment * std::abs(w.normal.dot(axis)) - hull_radius;
      w.object->setUserIndex2(d > kWallSkipDistance ? kFarWall : 0);
    }
  }

  static void pre_tick(btDynamicsWorld* w, btScalar /*dt*/) {
    auto* self = static_cast<Impl*>(w->getWorldUserInfo());
    // Bullet clears forces once per stepSimulation, not per internal tick.
    w->clearForces();
    self->hull->applyCentralForce(to_bt(self->force_W));
    self->hull->applyTorque(to_bt(self->torque_W));
  }

  btCollisionShape* add_shape(std::unique_ptr<btCollisionShape> s) {
    shapes.push_back(std::move(s));
    return shapes.back().get();
  }

  // A static triangle mesh over the mesh's own double vertices and int indices. Margin 0: a
  // triangle's margin would move its surface outwards (a convex primitive's margin lies inside
  // its extent), so the hull would stop short of the surface the flow model sees.
  btCollisionShape* add_mesh(const std::shared_ptr<const mesh::MeshQuery>& query) {
    meshes.push_back(query);
    const mesh::TriangleMesh& m = query->mesh();
    btIndexedMesh part;
    part.m_numTriangles = static_cast<int>(m.triangles.size());
    part.m_triangleIndexBase = reinterpret_cast<const unsigned char*>(m.triangles.data());
    part.m_triangleIndexStride = static_cast<int>(sizeof(std::array<int, 3>));
    part.m_indexType = PHY_INTEGER;
    part.m_numVertices = static_cast<int>(m.vertices.size());
    part.m_vertexBase = reinterpret_cast<const unsigned char*>(m.vertices.data());
    static_assert(sizeof(math::Vec3) == 3 * sizeof(double), "Bullet reads packed xyz doubles");
    part.m_vertexStride = static_cast<int>(sizeof(math::Vec3));
    part.m_vertexType = PHY_DOUBLE;
    auto array = std::make_unique<btTriangleIndexVertexArray>();
    array->addIndexedMesh(part, PHY_INTEGER);
    // The quantized tree packs a triangle's index into 21 bits (btQuantizedBvh.h: 31 bits less
    // MAX_NUM_PARTS_IN_BITS); past 2^21 triangles its indices wrap and Bullet reads a mesh
    // part that does not exist. Larger meshes (the loader allows 5 million) get the plain
    // tree, 64 bytes a node instead of 16.
    constexpr std::size_t kQuantizedTriangles = std::size_t{1} << 21;
    const bool quantized = m.triangles.size() < kQuantizedTriangles;
    auto shape = std::make_unique<btBvhTriangleMeshShape>(array.get(), quantized);
    shape->setMargin(0);
    mesh_arrays.push_back(std::move(array));
    return add_shape(std::move(shape));
  }

  void add_obstacle(int index, const geometry::Shape& shape) {
    btTransform pose = btTransform::getIdentity();
    btCollisionShape* s = nullptr;
    if (const auto* w = std::get_if<geometry::Wall>(&shape)) {
      s = add_shape(
          std::make_unique<btStaticPlaneShape>(to_bt(w->normal), w->normal.dot(w->point)));
    } else if (const auto* b = std::get_if<geometry::Box>(&shape)) {
      s = add_shape(std::make_unique<btBoxShape>(to_bt(b->half_extents)));
      pose.setOrigin(to_bt(b->center));
      pose.setRotation(to_bt(b->rotation));
    } else if (const auto* c = std::get_if<geometry::Cylinder>(&shape)) {
      s = add_shape(
          std::make_unique<btCylinderShapeZ>(btVector3{c->radius, c->radius, c->length / 2}));
      pose.setOrigin(to_bt(c->center));
      pose.setRotation(to_bt(math::Quat::FromTwoVectors(math::Vec3::UnitZ(), c->axis)));
    } else if (const auto* sp = std::get_if<geometry::Sphere>(&shape)) {
      s = add_shape(std::make_unique<btSphereShape>(sp->radius));
      pose.setOrigin(to_bt(sp->center));
    } else if (const auto* m = std::get_if<geometry::Mesh>(&shape)) {
      s = add_mesh(m->query);  // already in world coordinates: identity pose
    }
    // A box's or cylinder's margin (Bullet's default 4 cm) lies inside its extent and rounds its
    // edges by that radius: with 1 mm, a nose 0.2 mm into a box near an edge or corner touched
    // nothing at 297 of 300 poses (224 of 300 on a cylinder's rims). Without, the distances are
    // the shapes' own; the hull's capsule keeps its radius as its margin, which is what GJK
    // needs. A sphere's margin is its radius: untouched.
    if (std::holds_alternative<geometry::Box>(shape) ||
        std::holds_alternative<geometry::Cylinder>(shape)) {
      s->setMargin(0);
    }
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(s);
    object->setWorldTransform(pose);
    object->setUserIndex(index);
    object->setActivationState(ISLAND_SLEEPING);  // static: no per-step bounding-box update
    if (const auto* w = std::get_if<geometry::Wall>(&shape))
      walls.push_back({object.get(), w->point, w->normal});
    obstacles.push_back(std::move(object));
    in_world.push_back(0);
  }

  void collect_contacts() {
    contacts.clear();
    const int n = dispatcher.getNumManifolds();
    for (int i = 0; i < n; ++i) {
      const btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
      const bool hull_is_0 = m->getBody0() == hull.get();
      if (!hull_is_0 && m->getBody1() != hull.get()) continue;
      const btCollisionObject* other = hull_is_0 ? m->getBody1() : m->getBody0();
      for (int j = 0; j < m->getNumContacts(); ++j) {
        const btManifoldPoint& p = m->getContactPoint(j);
        // Bullet reports points ~8 mm before touching; its speculative contacts then stop the
        // hull at a gap of ~1e-12 m rather than in penetration, so "touching" allows 1 µm.
        if (p.getDistance() > kTouchTolerance) continue;
        ContactPoint c;
        c.obstacle = other->getUserIndex();
        c.point_W = from_bt(hull_is_0 ? p.getPositionWorldOnB() : p.getPositionWorldOnA());
        // m_normalWorldOnB points from B towards A.
        c.normal_W = hull_is_0 ? from_bt(p.m_normalWorldOnB) : -from_bt(p.m_normalWorldOnB);
        c.distance = p.getDistance();
        contacts.push_back(c);
      }
    }
  }
};

BulletWorld::BulletWorld(const model::Model& model) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.world.setGravity(btVector3(0, 0, 0));  // weight and buoyancy are part of the wrench
  // Resolve penetration by position correction only: the default Baumgarte velocity push
  // throws the hull back from mesh contacts.
  s.world.getSolverInfo().m_splitImpulse = true;
  s.world.getSolverInfo().m_splitImpulsePenetrationThreshold = 0;
  s.world.setInternalTickCallback(&Impl::pre_tick, &s, /*isPreTick=*/true);
  s.world.setForceUpdateAllAabbs(false);  // only the hull moves
  s.dispatcher.setNearCallback(&near_callback);

  const model::Vehicle& v = model.vehicle;
  const double a = v.params.radius;
  s.hull_radius = a;
  s.hull_half_segment = 0.5 * (v.params.length - 2 * a);
  s.r_GB = v.r_GB;
  const double reach = btCapsuleShapeX(a, v.params.length - 2 * a)
                           .getContactBreakingThreshold(gContactBreakingThreshold);
  btCollisionShape* capsule =
      s.add_shape(std::make_unique<ReachingCapsule>(a, v.params.length - 2 * a, reach));
  btCollisionShape* hull_shape = capsule;
  if (v.r_GB.norm() > 0) {  // the rigid body's origin is G; the capsule is centred on B
    auto compound = std::make_unique<btCompoundShape>();
    btTransform child = btTransform::getIdentity();
    child.setOrigin(to_bt(v.r_GB));
    compound->addChildShape(child, capsule);
    hull_shape = s.add_shape(std::move(compound));
  }
  // Bullet needs a diagonal inertia. It only enters contact resolution: free motion follows
  // the virtual mass through the applied force and torque.
  s.mass = v.mass;
  s.inertia_B = v.inertia.diagonal().asDiagonal();
  s.motion_state = std::make_unique<btDefaultMotionState>();
  btRigidBody::btRigidBodyConstructionInfo info(v.mass, s.motion_state.get(), hull_shape,
                                                to_bt(v.inertia.diagonal()));
  info.m_friction = 0.5;
  info.m_restitution = 0;
  s.hull = std::make_unique<btRigidBody>(info);
  s.hull->setActivationState(DISABLE_DEACTIVATION);
  s.hull->setFlags(s.hull->getFlags() & ~(BT_ENABLE_GYROSCOPIC_FORCE_EXPLICIT |
                                          BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_WORLD |
                                          BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY));
  s.hull->setSleepingThresholds(0, 0);
  s.hull->setDamping(0, 0);
  s.world.addRigidBody(s.hull.get());

  for (size_t i = 0; i < model.obstacles.size(); ++i) {
    s.add_obstacle(static_cast<int>(i), model.obstacles[i].shape);
  }
  s.model = &model;
  s.near_only = model.obstacle_index && model.obstacle_index->size() == model.obstacles.size() &&
                model.obstacle_bounds.size() == model.obstacles.size();
  for (size_t i = 0; i < model.obstacles.size(); ++i) {
    // Unbounded obstacles (walls) stay; the others come and go with the hull (update_members).
    if (!s.near_only || !std::isfinite(model.obstacle_bounds[i].radius)) s.add_to_world(i);
  }
}

BulletWorld::~BulletWorld() {
  Impl& s = *impl_;
  s.world.removeRigidBody(s.hull.get());
  for (size_t i = 0; i < s.obstacles.size(); ++i) {
    if (s.in_world[i]) s.world.removeCollisionObject(s.obstacles[i].get());
  }
}

void BulletWorld::set_state(const BodyState& state) {
  btTransform t(to_bt(state.q_WB.normalized()), to_bt(state.p_WB));
  impl_->hull->setCenterOfMassTransform(t);
  impl_->hull->setLinearVelocity(to_bt(state.v_W));
  impl_->hull->setAngularVelocity(to_bt(state.w_W));
}

BodyState BulletWorld::state() const {
  const btTransform& t = impl_->hull->getCenterOfMassTransform();
  BodyState s;
  s.p_WB = from_bt(t.getOrigin());
  s.q_WB = from_bt(t.getRotation());
  s.v_W = from_bt(impl_->hull->getLinearVelocity());
  s.w_W = from_bt(impl_->hull->getAngularVelocity());
  return s;
}

void BulletWorld::step(double dt, const math::Vec3& a_W, const math::Vec3& alpha_W) {
  Impl& s = *impl_;
  const math::Mat3 r = from_bt(s.hull->getCenterOfMassTransform().getRotation()).toRotationMatrix();
  s.force_W = s.mass * a_W;
  s.torque_W = r * s.inertia_B * r.transpose() * alpha_W;
  s.mark_far_walls();
  s.update_members(dt);
  s.world.stepSimulation(dt, /*maxSubSteps=*/0);  // exactly one internal tick of dt
  s.collect_contacts();
}

const std::vector<ContactPoint>& BulletWorld::contacts() const { return impl_->contacts; }

}  // namespace snookie::physics
