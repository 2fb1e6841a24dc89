/* plugtherm's topics from another vendor: a Cyclone DDS 0.10 program (C API, types generated
 * by Cyclone's idlc from idl/plugtherm.idl) against live plugtherm processes (Fast DDS 2.9).
 *
 *   cyclone_probe edge DOMAIN ZONE OTHER_ZONE
 *     The house and the trainer of a plugtherm-edge (--lockstep --trainer remote) for ZONE:
 *     writes ZoneState, BookWatermark, TrainRefusal and ModelUpdate; reads Setpoint,
 *     AgentStatus, Transition and TrainRequest, and checks each key and value against what it
 *     wrote or against another topic. Also writes OTHER_ZONE's states, for the filter check.
 *   cyclone_probe trainer DOMAIN ZONE OTHER_ZONE WIDTHS
 *     An agent of two zones to a plugtherm-trainer: writes Transition and TrainRequest; reads
 *     BookWatermark, TrainRefusal and ModelUpdate. WIDTHS (e.g. 4,10,10,3) is the trainer's
 *     network, for the base model sent with a request.
 *   cyclone_probe house DOMAIN SECONDS ZONE...
 *     Listens to a distributed plugtherm-sim run (until it goes quiet): every ZoneState,
 *     Setpoint and AgentStatus of the zones, each status's readings equal to its step's state
 *     and its set-point to the step's Setpoint.
 *
 * Exits 0 when every check passed, 1 naming the first that failed. Participants are configured
 * by CYCLONEDDS_URI (deploy/dds/cyclonedds.xml). */
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#include "dds/dds.h"
#include "plugtherm.h"

/* control::kLastSetpointSource (core/control/setpoint_source.h): a C probe cannot include it. */
#define LAST_SETPOINT_SOURCE 12
#define SOURCE_RULE 7 /* control::SetpointSource::kRule: a transition's source must be a learning move */

#define MAX_STEPS 512
#define MAX_SAMPLES 64

/* ---- checks ---- */

static void Fail(const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  fputs("cyclone_probe: FAIL: ", stdout);
  vprintf(fmt, ap);
  fputc('\n', stdout);
  va_end(ap);
  exit(1);
}

#define CHECK(cond, ...) \
  do {                   \
    if (!(cond)) Fail(__VA_ARGS__); \
  } while (0)

static dds_entity_t Ok(dds_entity_t e, const char* what) {
  if (e < 0) Fail("%s: %s", what, dds_strretcode(e));
  return e;
}

static dds_time_t Now(void) { return dds_time(); }

/* ---- entities with plugtherm's QoS presets (core/dds/qos_presets.h) ---- */

typedef enum { kLatestState, kCommand, kTrainingData, kRequest, kLatched } Preset;

static dds_qos_t* QosFor(Preset p, bool reader) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
  dds_qset_durability(q, p == kLatched ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  /* Writers keep what plugtherm's keep (the latest per zone, every transition); readers keep
   * all, since the checks want every sample that arrives. History is not matched on. */
  if (reader || p == kTrainingData) dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
  else dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
  return q;
}

typedef struct {
  dds_entity_t participant;
} Node;

static dds_entity_t Topic(Node* n, const dds_topic_descriptor_t* d, const char* name) {
  return Ok(dds_create_topic(n->participant, d, name, NULL, NULL), name);
}

static dds_entity_t Writer(Node* n, const dds_topic_descriptor_t* d, const char* name, Preset p) {
  dds_qos_t* q = QosFor(p, false);
  dds_entity_t w = Ok(dds_create_writer(n->participant, Topic(n, d, name), q, NULL), name);
  dds_delete_qos(q);
  return w;
}

static dds_entity_t Reader(Node* n, const dds_topic_descriptor_t* d, const char* name, Preset p) {
  dds_qos_t* q = QosFor(p, true);
  dds_entity_t r = Ok(dds_create_reader(n->participant, Topic(n, d, name), q, NULL), name);
  dds_delete_qos(q);
  return r;
}

static void Write(dds_entity_t w, const void* sample, const char* what) {
  dds_return_t rc = dds_write(w, sample);
  if (rc < 0) Fail("write %s: %s", what, dds_strretcode(rc));
}

static int32_t MatchedReaders(dds_entity_t w) {
  dds_publication_matched_status_t st;
  return dds_get_publication_matched_status(w, &st) == 0 ? (int32_t)st.current_count : 0;
}

static int32_t MatchedWriters(dds_entity_t r) {
  dds_subscription_matched_status_t st;
  return dds_get_subscription_matched_status(r, &st) == 0 ? (int32_t)st.current_count : 0;
}

/* Waits until `e` has matched `count` plugtherm endpoints: the discovery across vendors under test.
 * A volatile or short exchange is lost to an endpoint that matches after it, so every endpoint the
 * checks read from must be matched before the first write. */
static void WaitForMatches(dds_entity_t e, int32_t (*matched)(dds_entity_t), const char* what, int32_t count,
                           double seconds) {
  const dds_time_t deadline = Now() + (dds_duration_t)(seconds * 1e9);
  while (matched(e) < count) {
    CHECK(Now() < deadline, "%d of %d plugtherm %ss of %s matched within %.0f s", (int)matched(e), (int)count,
          matched == MatchedReaders ? "reader" : "writer", what, seconds);
    dds_sleepfor(DDS_MSECS(10));
  }
}

static void WaitForMatch(dds_entity_t e, int32_t (*matched)(dds_entity_t), const char* what, double seconds) {
  WaitForMatches(e, matched, what, 1, seconds);
}

/* Takes every waiting valid sample of `r` and hands each to `fn`. */
typedef void (*SampleFn)(const void* sample, void* ctx);
static int TakeAll(dds_entity_t r, SampleFn fn, void* ctx) {
  void* samples[MAX_SAMPLES] = {NULL};
  dds_sample_info_t infos[MAX_SAMPLES];
  int taken = 0, n;
  while ((n = dds_take(r, samples, infos, MAX_SAMPLES, MAX_SAMPLES)) > 0) {
    for (int i = 0; i < n; ++i)
      if (infos[i].valid_data) {
        fn(samples[i], ctx);
        ++taken;
      }
    dds_return_loan(r, samples, n);
  }
  if (n < 0) Fail("take: %s", dds_strretcode(n));
  return taken;
}

/* ---- the Q model codec (core/learning/q_model_codec.h): "PTQM", u32 1, u32 L, u32 widths[L],
 *      f32 mean[in], f32 scale[in], f32 params, u32 CRC-32 (zlib) of the preceding bytes ---- */

typedef struct {
  uint32_t widths[16];
  uint32_t count;
} Shape;

static size_t FloatCount(const Shape* s) {
  size_t n = 2 * s->widths[0];
  for (uint32_t i = 1; i < s->count; ++i) n += (size_t)s->widths[i] * (s->widths[i - 1] + 1);
  return n;
}

static size_t ModelBytes(const Shape* s) { return 12 + 4 * s->count + 4 * FloatCount(s) + 4; }

/* A model of shape `s` with zero weights and unit input scaling. The caller frees it. */
static dds_sequence_octet ZeroModel(const Shape* s) {
  dds_sequence_octet m = {0};
  m._length = m._maximum = (uint32_t)ModelBytes(s);
  m._buffer = calloc(m._length, 1);
  m._release = true;
  uint8_t* p = m._buffer;
  memcpy(p, "PTQM", 4);
  const uint32_t version = 1;
  memcpy(p + 4, &version, 4);
  memcpy(p + 8, &s->count, 4);
  memcpy(p + 12, s->widths, 4 * s->count);
  float* scale = (float*)(p + 12 + 4 * s->count) + s->widths[0];
  for (uint32_t i = 0; i < s->widths[0]; ++i) scale[i] = 1.0f;
  const uint32_t crc = (uint32_t)crc32(0L, p, m._length - 4);
  memcpy(p + m._length - 4, &crc, 4);
  return m;
}

/* Checks a model plugtherm sent: format, shape (when given) and checksum. Returns its shape. */
static Shape CheckModel(const dds_sequence_octet* m, const Shape* expected, const char* what) {
  Shape s = {{0}, 0};
  CHECK(m->_length >= 16 && memcmp(m->_buffer, "PTQM", 4) == 0, "%s: no PTQM model (%u bytes)", what, m->_length);
  uint32_t version, crc;
  memcpy(&version, m->_buffer + 4, 4);
  memcpy(&s.count, m->_buffer + 8, 4);
  CHECK(version == 1 && s.count >= 2 && s.count <= 16, "%s: format %u, %u layers", what, version, s.count);
  memcpy(s.widths, m->_buffer + 12, 4 * s.count);
  CHECK(m->_length == ModelBytes(&s), "%s: %u bytes, the shape needs %zu", what, m->_length, ModelBytes(&s));
  memcpy(&crc, m->_buffer + m->_length - 4, 4);
  CHECK(crc == (uint32_t)crc32(0L, m->_buffer, m->_length - 4), "%s: CRC-32 mismatch", what);
  if (expected != NULL)
    CHECK(s.count == expected->count && memcmp(s.widths, expected->widths, 4 * s.count) == 0, "%s: another shape", what);
  return s;
}

/* ---- edge: the house and the trainer of one plugtherm-edge ---- */

/* 2021-01-04 (a Monday) 07:00, local civil seconds; a step is 10 minutes. */
static const int64_t kStart = 18631LL * 86400 + 7 * 3600;
static const uint64_t kFakeTrainerDigest = 0x0123456789abcdefULL;

typedef struct {
  const char* zone;
  const char* other;
  dds_entity_t states, marks, refusals, models;        /* written by us */
  dds_entity_t setpoints, statuses, transitions, requests;  /* read */
  dds_entity_t waitset;      /* wakes on a sample of any of them */
  plugtherm_msg_ZoneState written[MAX_STEPS + 2];
  int64_t step;              /* the step whose answer we wait for */
  bool answered;             /* its Setpoint came */
  double setpoint_of[MAX_STEPS + 2];
  int setpoint_source_of[MAX_STEPS + 2];
  bool have_setpoint[MAX_STEPS + 2];
  int64_t last_seq;          /* the highest transition seen */
  int64_t step_time_of[MAX_STEPS + 2]; /* per seq */
  int64_t resend_from;       /* after a watermark: transitions from here come again */
  int resent;
  int requests_seen;
  uint64_t last_request_id;
  uint64_t answered_version; /* the ModelUpdate version we sent */
  plugtherm_msg_AgentStatus last_status;
  bool have_status;
  int n_statuses, n_setpoints, transitions_checked;
} Edge;

/* Readings a float holds exactly (a Transition carries them as float), distinct per step. */
static plugtherm_msg_ZoneState StateOf(const char* zone, int64_t step, bool other) {
  plugtherm_msg_ZoneState s;
  memset(&s, 0, sizeof s);
  s.zone_id = (char*)zone;
  s.step = step;
  s.time_s = kStart + 600 * step;
  s.outdoor_c = (other ? 30.0 : -2.0) + 0.25 * (double)(step % 16);
  s.solar_w_m2 = 12.5 * (double)(step % 9);
  s.indoor_rh_pct = 40.0 + 0.5 * (double)(step % 5);
  s.indoor_c = (other ? 26.0 : 20.0) + 0.25 * (double)(step % 12);
  s.mean_radiant_c = s.indoor_c - 0.5;
  s.energy_kwh = 0.015625 * (double)(1 + step % 7);
  return s;
}

static void OnSetpoint(const void* p, void* ctx) {
  const plugtherm_msg_Setpoint* sp = p;
  Edge* e = ctx;
  CHECK(strcmp(sp->zone_id, e->zone) == 0, "a Setpoint of zone '%s' (there is only an agent of %s)", sp->zone_id, e->zone);
  CHECK(sp->step >= 1 && sp->step <= e->step, "Setpoint of step %lld while waiting for %lld", (long long)sp->step, (long long)e->step);
  CHECK(sp->setpoint_c >= 10.0 && sp->setpoint_c <= 35.0 && sp->source <= LAST_SETPOINT_SOURCE, "Setpoint %.3f C source %u", sp->setpoint_c, sp->source);
  e->setpoint_of[sp->step] = sp->setpoint_c;
  e->setpoint_source_of[sp->step] = sp->source;
  e->have_setpoint[sp->step] = true;
  if (sp->step == e->step) e->answered = true;
  ++e->n_setpoints;
}

static void OnStatus(const void* p, void* ctx) {
  const plugtherm_msg_AgentStatus* st = p;
  Edge* e = ctx;
  CHECK(strcmp(st->zone_id, e->zone) == 0, "an AgentStatus of zone '%s'", st->zone_id);
  CHECK(st->step >= 1 && st->step <= e->step, "AgentStatus of step %lld", (long long)st->step);
  const plugtherm_msg_ZoneState* w = &e->written[st->step];
  CHECK(st->indoor_c == w->indoor_c && st->indoor_rh_pct == w->indoor_rh_pct,
        "AgentStatus step %lld: indoor %.17g C %.17g %% but we wrote %.17g C %.17g %%", (long long)st->step, st->indoor_c,
        st->indoor_rh_pct, w->indoor_c, w->indoor_rh_pct);
  if (e->have_setpoint[st->step])
    CHECK(st->setpoint_c == e->setpoint_of[st->step] && st->source == e->setpoint_source_of[st->step],
          "AgentStatus step %lld: set-point %.17g (source %u), its Setpoint said %.17g (source %d)", (long long)st->step,
          st->setpoint_c, st->source, e->setpoint_of[st->step], e->setpoint_source_of[st->step]);
  CHECK(isfinite(st->pmv) && isfinite(st->epsilon) && st->hold_reason != NULL, "AgentStatus step %lld: pmv %g epsilon %g",
        (long long)st->step, st->pmv, st->epsilon);
  CHECK(st->rejected_models == 0, "the agent rejected %llu of our models", (unsigned long long)st->rejected_models);
  e->last_status = *st;
  e->last_status.zone_id = NULL;
  e->last_status.hold_reason = NULL;
  e->have_status = true;
  ++e->n_statuses;
}

static bool SameReadings(const double v[4], const plugtherm_msg_ZoneState* s) {
  return v[0] == s->outdoor_c && v[1] == s->solar_w_m2 && v[2] == s->indoor_rh_pct && v[3] == s->indoor_c;
}

/* A transition's readings are those written at its step and the next; its energy the next's. */
static void CheckTransitionValues(const plugtherm_msg_Transition* t, const Edge* e) {
  const int64_t j = (t->step_time_s - kStart) / 600;
  CHECK(j >= 1 && j < e->step && kStart + 600 * j == t->step_time_s, "Transition %lld at %lld, no step of ours",
        (long long)t->seq, (long long)t->step_time_s);
  CHECK(SameReadings(t->state, &e->written[j]), "Transition %lld: state differs from step %lld's readings", (long long)t->seq,
        (long long)j);
  CHECK(SameReadings(t->next_state, &e->written[j + 1]), "Transition %lld: next_state differs from step %lld's readings",
        (long long)t->seq, (long long)(j + 1));
  CHECK(t->energy_kwh == e->written[j + 1].energy_kwh, "Transition %lld: energy %.17g, step %lld wrote %.17g",
        (long long)t->seq, t->energy_kwh, (long long)(j + 1), e->written[j + 1].energy_kwh);
  CHECK(t->action <= 2 && isfinite(t->pmv) && isfinite(t->next_pmv), "Transition %lld: action %u pmv %g", (long long)t->seq,
        t->action, t->pmv);
}

static void OnTransition(const void* p, void* ctx) {
  const plugtherm_msg_Transition* t = p;
  Edge* e = ctx;
  CHECK(strcmp(t->zone_id, e->zone) == 0, "a Transition of zone '%s'", t->zone_id);
  CheckTransitionValues(t, e);
  if (t->seq <= e->last_seq) { /* a resend the watermark asked for: the same transition */
    CHECK(e->resend_from > 0 && t->seq >= e->resend_from, "Transition %lld again, not asked for", (long long)t->seq);
    CHECK(t->step_time_s == e->step_time_of[t->seq], "Transition %lld resent with another step time", (long long)t->seq);
    ++e->resent;
    return;
  }
  CHECK(t->seq == e->last_seq + 1, "Transition %lld after %lld: not contiguous", (long long)t->seq, (long long)e->last_seq);
  e->step_time_of[t->seq] = t->step_time_s;
  e->last_seq = t->seq;
  ++e->transitions_checked;
}

/* The first request is refused, the second answered with its own base model as version +1. */
static void OnRequest(const void* p, void* ctx) {
  const plugtherm_msg_TrainRequest* r = p;
  Edge* e = ctx;
  CHECK(strcmp(r->zone_id, e->zone) == 0, "a TrainRequest of zone '%s'", r->zone_id);
  CHECK(r->request_id > e->last_request_id, "TrainRequest id %llu after %llu", (unsigned long long)r->request_id,
        (unsigned long long)e->last_request_id);
  CHECK(r->up_to_seq >= 1 && r->up_to_seq <= e->last_seq, "TrainRequest up to %lld, %lld transitions seen",
        (long long)r->up_to_seq, (long long)e->last_seq);
  CHECK(r->tradeoff >= 0 && r->tradeoff <= 1 && r->config_digest != 0, "TrainRequest tradeoff %g digest %llx", r->tradeoff,
        (unsigned long long)r->config_digest);
  CheckModel(&r->base_model, NULL, "TrainRequest base_model");
  e->last_request_id = r->request_id;
  ++e->requests_seen;
  printf("cyclone_probe: TrainRequest %llu of %s up to %lld, base version %llu, %u model bytes\n",
         (unsigned long long)r->request_id, r->zone_id, (long long)r->up_to_seq, (unsigned long long)r->base_version,
         r->base_model._length);
  if (e->requests_seen == 1) {
    plugtherm_msg_TrainRefusal f = {(char*)e->zone, r->request_id, r->config_digest, kFakeTrainerDigest};
    Write(e->refusals, &f, "TrainRefusal");
    return;
  }
  if (e->answered_version != 0) return;  /* later ones: let the agent's timeout train locally */
  plugtherm_msg_ModelUpdate u;
  memset(&u, 0, sizeof u);
  u.zone_id = (char*)e->zone;
  u.version = r->base_version + 1;
  u.request_id = r->request_id;
  u.trained_up_to_seq = r->up_to_seq;
  u.model = r->base_model;
  Write(e->models, &u, "ModelUpdate");
  e->answered_version = u.version;
}

static void DrainEdge(Edge* e) {
  TakeAll(e->setpoints, OnSetpoint, e);
  TakeAll(e->transitions, OnTransition, e);
  TakeAll(e->requests, OnRequest, e);
  TakeAll(e->statuses, OnStatus, e);
}

/* Writes step `k`'s states (the other zone's, then ours) until the agent answers ours; returns
 * the round trip from the first write of ours to its Setpoint. */
static dds_duration_t Step(Edge* e, int64_t k) {
  e->step = k;
  e->answered = false;
  e->written[k] = StateOf(e->zone, k, false);
  const plugtherm_msg_ZoneState other = StateOf(e->other, k, true);
  const dds_time_t start = Now();
  while (!e->answered) {
    CHECK(Now() - start < DDS_SECS(60), "no Setpoint for step %lld within 60 s", (long long)k);
    Write(e->states, &other, "ZoneState");
    Write(e->states, &e->written[k], "ZoneState");
    /* An agent still matching misses a volatile state: write it again after a second. */
    const dds_time_t again = Now() + DDS_SECS(1);
    while (!e->answered && Now() < again) {
      dds_waitset_wait(e->waitset, NULL, 0, DDS_MSECS(100));
      DrainEdge(e);
    }
  }
  return Now() - start;
}

static int CompareDurations(const void* a, const void* b) {
  const dds_duration_t x = *(const dds_duration_t*)a, y = *(const dds_duration_t*)b;
  return (x > y) - (x < y);
}

static void WriteWatermark(Edge* e, const char* zone, int64_t seq) {
  plugtherm_msg_BookWatermark w = {(char*)zone, seq};
  Write(e->marks, &w, "BookWatermark");
}

static bool EdgeDone(const Edge* e) {
  const plugtherm_msg_AgentStatus* s = &e->last_status;
  return e->have_status && e->answered_version != 0 && s->remote_refused == 1 && s->remote_answered >= 1 &&
         s->model_version >= e->answered_version && s->rejected_readings == 1 && e->resent >= 2;
}

/* `state_readers`: the plugtherm readers of zone_state to wait for (the agent and any echo beside it). */
static int RunEdge(Node* n, const char* zone, const char* other, int32_t state_readers) {
  static Edge e;
  e.zone = zone;
  e.other = other;
  e.states = Writer(n, &plugtherm_msg_ZoneState_desc, "plugtherm/zone_state", kLatestState);
  e.marks = Writer(n, &plugtherm_msg_BookWatermark_desc, "plugtherm/book_watermark", kLatestState);
  e.refusals = Writer(n, &plugtherm_msg_TrainRefusal_desc, "plugtherm/train_refusal", kRequest);
  e.models = Writer(n, &plugtherm_msg_ModelUpdate_desc, "plugtherm/model_update", kLatched);
  e.setpoints = Reader(n, &plugtherm_msg_Setpoint_desc, "plugtherm/setpoint", kCommand);
  e.statuses = Reader(n, &plugtherm_msg_AgentStatus_desc, "plugtherm/agent_status", kLatched);
  e.transitions = Reader(n, &plugtherm_msg_Transition_desc, "plugtherm/transition", kTrainingData);
  e.requests = Reader(n, &plugtherm_msg_TrainRequest_desc, "plugtherm/train_request", kRequest);
  WaitForMatches(e.states, MatchedReaders, "plugtherm/zone_state", state_readers, 30);
  WaitForMatch(e.marks, MatchedReaders, "plugtherm/book_watermark", 30);
  WaitForMatch(e.refusals, MatchedReaders, "plugtherm/train_refusal", 30);  /* volatile: lost if unmatched */
  WaitForMatch(e.models, MatchedReaders, "plugtherm/model_update", 30);
  WaitForMatch(e.setpoints, MatchedWriters, "plugtherm/setpoint", 30);
  WaitForMatch(e.requests, MatchedWriters, "plugtherm/train_request", 30);
  e.waitset = Ok(dds_create_waitset(n->participant), "waitset");
  const dds_entity_t readers[4] = {e.setpoints, e.statuses, e.transitions, e.requests};
  for (int i = 0; i < 4; ++i)
    Ok(dds_waitset_attach(e.waitset, Ok(dds_create_readcondition(readers[i], DDS_ANY_STATE), "readcondition"), 0), "attach");
  /* Round trips of the steps without a train request (a retrain is not the network's time). */
  static dds_duration_t trips[MAX_STEPS];
  int n_trips = 0;
  int64_t k = 1;
  for (; k <= MAX_STEPS && !EdgeDone(&e); ++k) {
    const int requests_before = e.requests_seen;
    const dds_duration_t trip = Step(&e, k);
    if (e.requests_seen == requests_before && k > 1) trips[n_trips++] = trip;
    if (k == 5) {  /* below zero: the agent refuses it and counts it; the other zone's never reaches it */
      WriteWatermark(&e, zone, -1);
      WriteWatermark(&e, other, -1);
    }
    if (k == 20) {  /* the trainer lacks the last two: the agent sends them again */
      CHECK(e.last_seq >= 3, "only %lld transitions by step 20", (long long)e.last_seq);
      e.resend_from = e.last_seq - 1;
      WriteWatermark(&e, zone, e.last_seq - 2);
    }
  }
  CHECK(EdgeDone(&e), "after %lld steps: %d requests, refused %llu, answered %llu, model version %llu (we sent %llu), "
        "rejected readings %llu (want 1), %d transitions resent (want 2)", (long long)k - 1, e.requests_seen,
        (unsigned long long)e.last_status.remote_refused, (unsigned long long)e.last_status.remote_answered,
        (unsigned long long)e.last_status.model_version, (unsigned long long)e.answered_version,
        (unsigned long long)e.last_status.rejected_readings, e.resent);
  printf("cyclone_probe: edge %s: %lld steps, %d setpoints, %d statuses, %d transitions checked, %d resent, %d train "
         "requests (one refused, one answered: model version %llu installed)\n",
         zone, (long long)k - 1, e.n_setpoints, e.n_statuses, e.transitions_checked, e.resent, e.requests_seen,
         (unsigned long long)e.last_status.model_version);
  CHECK(n_trips > 0, "no round trip measured");
  qsort(trips, (size_t)n_trips, sizeof trips[0], CompareDurations);
  printf("cyclone_probe: ZoneState (Cyclone) -> Setpoint (plugtherm-edge) round trip over %d steps: median %.0f us, "
         "p99 %.0f us\n", n_trips, (double)trips[n_trips / 2] / 1e3, (double)trips[(n_trips * 99) / 100] / 1e3);
  return 0;
}

/* ---- trainer: an agent of two zones to one plugtherm-trainer ---- */

typedef struct {
  const char* zones[2];
  int64_t sent[2];      /* transitions written per zone */
  int64_t mark[2];      /* the trainer's watermark per zone */
  uint64_t trainer_digest;
  int refusals;
  const Shape* shape;
  plugtherm_msg_ModelUpdate updates[2];
  bool updated[2];
} Trainer;

static int ZoneIndex(const Trainer* t, const char* zone) {
  for (int i = 0; i < 2; ++i)
    if (strcmp(zone, t->zones[i]) == 0) return i;
  Fail("a sample of zone '%s', which we never wrote", zone);
  return -1;
}

static void OnMark(const void* p, void* ctx) {
  const plugtherm_msg_BookWatermark* w = p;
  Trainer* t = ctx;
  const int z = ZoneIndex(t, w->zone_id);
  CHECK(w->contiguous_seq >= t->mark[z] && w->contiguous_seq <= t->sent[z], "BookWatermark of %s: %lld after %lld, %lld sent",
        w->zone_id, (long long)w->contiguous_seq, (long long)t->mark[z], (long long)t->sent[z]);
  t->mark[z] = w->contiguous_seq;
}

static void OnRefusal(const void* p, void* ctx) {
  const plugtherm_msg_TrainRefusal* f = p;
  Trainer* t = ctx;
  CHECK(ZoneIndex(t, f->zone_id) == 0 && f->request_id == 1 && f->agent_digest == 0 && f->trainer_digest != 0,
        "TrainRefusal %s #%llu digests %llx / %llx: not the refusal of request 1 (digest 0)", f->zone_id,
        (unsigned long long)f->request_id, (unsigned long long)f->agent_digest, (unsigned long long)f->trainer_digest);
  t->trainer_digest = f->trainer_digest;
  ++t->refusals;
}

static void OnUpdate(const void* p, void* ctx) {
  const plugtherm_msg_ModelUpdate* u = p;
  Trainer* t = ctx;
  const int z = ZoneIndex(t, u->zone_id);
  CHECK(!t->updated[z], "a second ModelUpdate of %s", u->zone_id);
  CHECK(u->version == 1 && u->request_id == (uint64_t)(2 + z) && u->trained_up_to_seq == t->sent[z],
        "ModelUpdate of %s: version %llu request %llu up to %lld; asked: version 1, request %d, up to %lld", u->zone_id,
        (unsigned long long)u->version, (unsigned long long)u->request_id, (long long)u->trained_up_to_seq, 2 + z,
        (long long)t->sent[z]);
  CheckModel(&u->model, t->shape, "ModelUpdate model");
  t->updated[z] = true;
}

static plugtherm_msg_Transition TransitionOf(const char* zone, int64_t seq, int z) {
  plugtherm_msg_Transition m;
  memset(&m, 0, sizeof m);
  m.zone_id = (char*)zone;
  m.seq = seq;
  m.step_time_s = kStart + 3600 + 600 * seq;
  for (int i = 0; i < 4; ++i) {
    const double base[4] = {5.0 + z, 100.0, 45.0, 21.0 + z};
    m.state[i] = base[i] + 0.25 * (double)(seq % 4);
    m.next_state[i] = base[i] + 0.25 * (double)((seq + 1) % 4);
  }
  m.action = (uint8_t)(seq % 3);
  m.energy_kwh = 0.05;
  m.pmv = -0.5 + 0.125 * (double)(seq % 8);
  m.next_pmv = -0.5 + 0.125 * (double)((seq + 1) % 8);
  m.setpoint_c = 21.0;
  m.source = SOURCE_RULE;
  return m;
}

static void Request(dds_entity_t w, Trainer* t, int z, uint64_t id, uint64_t digest, dds_sequence_octet base) {
  plugtherm_msg_TrainRequest r;
  memset(&r, 0, sizeof r);
  r.zone_id = (char*)t->zones[z];
  r.request_id = id;
  r.up_to_seq = t->sent[z];
  r.tradeoff = 0.5;
  r.init_seed = 20261216;
  r.base_model = base;
  r.config_digest = digest;
  Write(w, &r, "TrainRequest");
}

/* Polls the trainer's three topics until `done` or 60 s pass. */
static void PollTrainer(dds_entity_t rd[3], Trainer* t, bool (*done)(const Trainer*), const char* what) {
  const dds_time_t deadline = Now() + DDS_SECS(60);
  while (!done(t)) {
    CHECK(Now() < deadline, "%s: not within 60 s (watermarks %lld/%lld, refusals %d, updates %d/%d)", what,
          (long long)t->mark[0], (long long)t->mark[1], t->refusals, t->updated[0], t->updated[1]);
    dds_sleepfor(DDS_MSECS(10));
    TakeAll(rd[0], OnMark, t);
    TakeAll(rd[1], OnRefusal, t);
    TakeAll(rd[2], OnUpdate, t);
  }
}

static bool BooksHoldAll(const Trainer* t) { return t->mark[0] == t->sent[0] && t->mark[1] == t->sent[1]; }
static bool Refused(const Trainer* t) { return t->refusals == 1; }
static bool Trained(const Trainer* t) { return t->updated[0] && t->updated[1]; }

static Shape ParseShape(const char* text) {
  Shape s = {{0}, 0};
  for (const char* p = text; *p != '\0' && s.count < 16;) {
    char* end;
    const unsigned long w = strtoul(p, &end, 10);
    CHECK(end != p && w >= 1 && w <= 256, "WIDTHS '%s': widths 1..256, comma separated", text);
    s.widths[s.count++] = (uint32_t)w;
    p = *end == ',' ? end + 1 : end;
    CHECK(*end == ',' || *end == '\0', "WIDTHS '%s': widths 1..256, comma separated", text);
  }
  CHECK(s.count >= 2, "WIDTHS '%s': at least inputs and outputs", text);
  return s;
}

static int RunTrainer(Node* n, const char* zone, const char* other, const char* widths) {
  const Shape shape = ParseShape(widths);
  Trainer t = {{zone, other}, {30, 12}, {0, 0}, 0, 0, &shape, {{0}}, {false, false}};
  dds_entity_t transitions = Writer(n, &plugtherm_msg_Transition_desc, "plugtherm/transition", kTrainingData);
  dds_entity_t requests = Writer(n, &plugtherm_msg_TrainRequest_desc, "plugtherm/train_request", kRequest);
  dds_entity_t rd[3] = {Reader(n, &plugtherm_msg_BookWatermark_desc, "plugtherm/book_watermark", kLatestState),
                        Reader(n, &plugtherm_msg_TrainRefusal_desc, "plugtherm/train_refusal", kRequest),
                        Reader(n, &plugtherm_msg_ModelUpdate_desc, "plugtherm/model_update", kLatched)};
  WaitForMatch(transitions, MatchedReaders, "plugtherm/transition", 30);
  WaitForMatch(requests, MatchedReaders, "plugtherm/train_request", 30);
  WaitForMatch(rd[0], MatchedWriters, "plugtherm/book_watermark", 30);
  WaitForMatch(rd[1], MatchedWriters, "plugtherm/train_refusal", 30);
  WaitForMatch(rd[2], MatchedWriters, "plugtherm/model_update", 30);
  for (int z = 0; z < 2; ++z)
    for (int64_t seq = 1; seq <= t.sent[z]; ++seq) {
      const plugtherm_msg_Transition m = TransitionOf(t.zones[z], seq, z);
      Write(transitions, &m, "Transition");
    }
  PollTrainer(rd, &t, BooksHoldAll, "the trainer's watermarks reaching what we sent");
  dds_sequence_octet base = ZeroModel(&shape);
  Request(requests, &t, 0, 1, 0, base);  /* digest 0: no configuration the trainer serves */
  PollTrainer(rd, &t, Refused, "a TrainRefusal for a request of digest 0");
  Request(requests, &t, 0, 2, t.trainer_digest, base);
  Request(requests, &t, 1, 3, t.trainer_digest, base);
  PollTrainer(rd, &t, Trained, "a ModelUpdate per zone");
  dds_sleepfor(DDS_MSECS(500));
  TakeAll(rd[1], OnRefusal, &t);  /* no refusal of the digest that matched */
  CHECK(t.refusals == 1, "%d refusals", t.refusals);
  printf("cyclone_probe: trainer: watermarks %lld (%s) and %lld (%s), request of digest 0 refused (trainer digest "
         "%016llx), one model per zone, %zu bytes each, CRC-32 good\n",
         (long long)t.mark[0], zone, (long long)t.mark[1], other, (unsigned long long)t.trainer_digest, ModelBytes(&shape));
  free(base._buffer);
  return 0;
}

/* ---- house: a listener to a distributed plugtherm-sim run ---- */

#define HOUSE_STEPS (92 * 144 + 2) /* a season of 10-minute steps */

typedef struct {
  plugtherm_msg_ZoneState state;
  double setpoint;
  bool have_state, have_setpoint;
} HouseStep;

typedef struct {
  char* const* zones;
  int count;
  HouseStep* steps[16];
  int64_t first_state[16]; /* the first step seen */
  int checked[16];         /* statuses equal to both their state and their Setpoint */
  int n_states, n_setpoints, n_statuses, n_statuses_checked;
  dds_time_t last_sample;
} House;

static int HouseZone(const House* h, const char* zone) {
  for (int i = 0; i < h->count; ++i)
    if (strcmp(zone, h->zones[i]) == 0) return i;
  Fail("a sample of zone '%s', not one of the run's", zone);
  return -1;
}

static HouseStep* At(House* h, int z, int64_t step) {
  CHECK(step >= 0 && step < HOUSE_STEPS, "step %lld of %s: beyond a season", (long long)step, h->zones[z]);
  h->last_sample = Now();
  return &h->steps[z][step];
}

static void OnHouseState(const void* p, void* ctx) {
  const plugtherm_msg_ZoneState* s = p;
  House* h = ctx;
  const int z = HouseZone(h, s->zone_id);
  HouseStep* at = At(h, z, s->step);
  CHECK(s->time_s > 0 && isfinite(s->indoor_c) && isfinite(s->outdoor_c) && s->energy_kwh >= 0,
        "ZoneState %s step %lld: time %lld indoor %g outdoor %g energy %g", s->zone_id, (long long)s->step,
        (long long)s->time_s, s->indoor_c, s->outdoor_c, s->energy_kwh);
  if (h->first_state[z] < 0) h->first_state[z] = s->step;
  at->state = *s;
  at->state.zone_id = NULL;
  at->have_state = true;
  ++h->n_states;
}

static void OnHouseSetpoint(const void* p, void* ctx) {
  const plugtherm_msg_Setpoint* sp = p;
  House* h = ctx;
  const int z = HouseZone(h, sp->zone_id);
  HouseStep* at = At(h, z, sp->step);
  ++h->n_setpoints;
  CHECK(sp->setpoint_c >= 10 && sp->setpoint_c <= 35 && sp->source <= LAST_SETPOINT_SOURCE, "Setpoint %s step %lld: %g C source %u",
        sp->zone_id, (long long)sp->step, sp->setpoint_c, sp->source);
  /* Writers keep the latest state per zone: a step's state may be overwritten before it reaches
   * us, so a Setpoint may come alone. Its status is then checked against it alone. */
  at->setpoint = sp->setpoint_c;
  at->have_setpoint = true;
}

static void OnHouseStatus(const void* p, void* ctx) {
  const plugtherm_msg_AgentStatus* st = p;
  House* h = ctx;
  const int z = HouseZone(h, st->zone_id);
  const HouseStep* at = At(h, z, st->step);
  ++h->n_statuses;
  if (at->have_setpoint)
    CHECK(st->setpoint_c == at->setpoint, "AgentStatus %s step %lld: set-point %.17g, its Setpoint %.17g", st->zone_id,
          (long long)st->step, st->setpoint_c, at->setpoint);
  if (!at->have_state) return; /* latched from before we matched, or its state was overwritten unsent */
  CHECK(st->indoor_c == at->state.indoor_c && st->indoor_rh_pct == at->state.indoor_rh_pct,
        "AgentStatus %s step %lld: indoor %.17g C %.17g %%, its ZoneState %.17g C %.17g %%", st->zone_id,
        (long long)st->step, st->indoor_c, st->indoor_rh_pct, at->state.indoor_c, at->state.indoor_rh_pct);
  if (at->have_setpoint) ++h->checked[z];
  ++h->n_statuses_checked;
}

/* Listens until `seconds` pass, or for 3 s after the last sample (the run is over). */
static int RunHouse(Node* n, double seconds, char* const* zones, int count) {
  CHECK(count >= 1 && count <= 16 && seconds > 0, "house: 1..16 zones, a positive time");
  House h = {zones, count, {NULL}, {0}, {0}, 0, 0, 0, 0, 0};
  for (int z = 0; z < count; ++z) h.first_state[z] = -1;
  for (int z = 0; z < count; ++z) h.steps[z] = calloc(HOUSE_STEPS, sizeof(HouseStep));
  dds_entity_t states = Reader(n, &plugtherm_msg_ZoneState_desc, "plugtherm/zone_state", kLatestState);
  dds_entity_t setpoints = Reader(n, &plugtherm_msg_Setpoint_desc, "plugtherm/setpoint", kCommand);
  dds_entity_t statuses = Reader(n, &plugtherm_msg_AgentStatus_desc, "plugtherm/agent_status", kLatched);
  const dds_time_t deadline = Now() + (dds_duration_t)(seconds * 1e9);
  while (Now() < deadline && (h.last_sample == 0 || Now() - h.last_sample < DDS_SECS(3))) {
    dds_sleepfor(DDS_MSECS(5));
    /* States first: a Setpoint or status taken in the same round then finds its step's state. */
    TakeAll(states, OnHouseState, &h);
    TakeAll(setpoints, OnHouseSetpoint, &h);
    TakeAll(statuses, OnHouseStatus, &h);
  }
  for (int z = 0; z < count; ++z)
    CHECK(h.first_state[z] >= 0 && h.checked[z] > 0, "house: %s: %s", zones[z],
          h.first_state[z] < 0 ? "no ZoneState" : "no status checked against both its state and its Setpoint");
  CHECK(h.n_setpoints > 0 && h.n_statuses_checked > 0, "house: %d states, %d setpoints, %d statuses checked", h.n_states,
        h.n_setpoints, h.n_statuses_checked);
  printf("cyclone_probe: house: %d states, %d setpoints, %d statuses (%d checked against their state and set-point)\n",
         h.n_states, h.n_setpoints, h.n_statuses, h.n_statuses_checked);
  for (int z = 0; z < count; ++z) free(h.steps[z]);
  return 0;
}

int main(int argc, char** argv) {
  if (argc < 3) {
    fprintf(stderr, "usage: %s edge DOMAIN ZONE OTHER_ZONE [STATE_READERS] | trainer DOMAIN ZONE OTHER_ZONE WIDTHS | house DOMAIN SECONDS ZONE...\n",
            argv[0]);
    return 2;
  }
  char* end;
  const long domain = strtol(argv[2], &end, 10);
  if (*end != '\0' || domain < 0 || domain > 232) {
    fprintf(stderr, "cyclone_probe: DOMAIN '%s': an integer 0..232\n", argv[2]);
    return 2;
  }
  Node n = {Ok(dds_create_participant((dds_domainid_t)domain, NULL, NULL), "participant")};
  int rc = 2;
  if (strcmp(argv[1], "edge") == 0 && (argc == 5 || argc == 6)) {
    const long readers = argc == 6 ? strtol(argv[5], &end, 10) : 1;
    if (argc == 6 && (*end != '\0' || readers < 1 || readers > 64)) {
      fprintf(stderr, "cyclone_probe: STATE_READERS '%s': an integer 1..64\n", argv[5]);
      rc = 2;
    } else {
      rc = RunEdge(&n, argv[3], argv[4], (int32_t)readers);
    }
  }
  else if (strcmp(argv[1], "trainer") == 0 && argc == 6) rc = RunTrainer(&n, argv[3], argv[4], argv[5]);
  else if (strcmp(argv[1], "house") == 0 && argc >= 5) rc = RunHouse(&n, atof(argv[3]), argv + 4, argc - 4);
  else fprintf(stderr, "cyclone_probe: unknown mode or arguments\n");
  dds_delete(n.participant);
  return rc;
}
