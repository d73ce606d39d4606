// The team blackboard of sim/blackboard.py (TeamBlackboard, the reference) in C++, and a team's
// whole controller stage in one call: for each robot its mates' values from the blackboard, one
// cycle of its compiled controller (through the model library's ddc_cycle_out), its public values
// back onto the blackboard and its (u, w, kick) into the command rows.
//
// Messages are rows over the team's public state names (indices given by the caller, who keeps
// the names); a message carries the names its sender published. Loss draws are made by the caller
// (numpy's generator, so that both implementations draw the same numbers): dds_board_undrawn says
// how many the next dds_board_deliver takes, one per receiver of each message, in sending order.

#include <cmath>
#include <cstdint>
#include <deque>
#include <vector>

namespace {

struct Message {
    int arrival = 0;
    int sender = 0;
    std::vector<int> receivers;
    std::vector<double> values;  // per team name (0 where the message lacks it)
    std::vector<char> has;       // whether the message carries that name
};

struct Entry {  // a receiver's latest message of one sender
    bool full = false;
    int arrival = 0;
    std::vector<double> values;
    std::vector<char> has;
};

}  // namespace

struct Board {
    Board(int members_, int delay_, double loss_, int stale_)
        : members(members_), delay(delay_ < 1 ? 1 : delay_), stale(stale_ < 1 ? 1 : stale_), loss(loss_),
          present(static_cast<std::size_t>(members_), 1), inbox(static_cast<std::size_t>(members_ * members_)) {}

    int members, delay, stale;
    double loss;
    int names = 0;
    std::vector<char> present;
    std::deque<Message> in_flight;  // by arrival (the latency is fixed): oldest first
    std::vector<Message> undrawn;   // sent, losses not drawn yet, in sending order
    long undrawn_count = 0;
    std::vector<Entry> inbox;  // [receiver * members + sender]

    Entry& entry(int receiver, int sender) { return inbox[static_cast<std::size_t>(receiver * members + sender)]; }

    bool fresh(const Entry& e, int sender, int cycle) const {
        return e.full && e.arrival > cycle - stale && present[static_cast<std::size_t>(sender)];
    }
};

using CycleFn = int (*)(void*, const double*, const double*, const int*, double*, double*, double*);

// One robot of a team as dds_team_cycle drives it (mirrored by TeamMember in sim/native/__init__.py).
struct TeamMember {
    void* handle;                 // the controller (ddc_create)
    void* cycle;                  // its library's ddc_cycle_out
    const double* inputs;         // its packed sensor row
    double* trace;                // its trace row at cycle 0; cycle k is trace_stride * k bytes on
    const std::int32_t* names;    // the team name index of each of its public states
    double* mates;                // n_public * team_size: the mates' values it reads
    std::int32_t* counts;         // n_public
    double* actuators;            // its actuator values (ddc_actuator_count of them)
    double* public_values;        // n_public
    std::int32_t n_public, team_size, u, w, kick, unused;
};

extern "C" {

Board* dds_board_new(int members, int delay, double loss, int stale) {
    return new Board(members, delay, loss, stale);
}

void dds_board_free(Board* b) { delete b; }

// The team has `names` public state names now (they only grow).
void dds_board_names(Board* b, int names) {
    if (names > b->names) b->names = names;
}

void dds_board_publish(Board* b, int cycle, int sender, const std::int32_t* names, const double* values, int n) {
    if (!b->present[static_cast<std::size_t>(sender)] || n <= 0) return;
    Message m;
    for (int r = 0; r < b->members; ++r)
        if (r != sender && b->present[static_cast<std::size_t>(r)]) m.receivers.push_back(r);
    if (m.receivers.empty()) return;
    m.arrival = cycle + b->delay;
    m.sender = sender;
    m.values.assign(static_cast<std::size_t>(b->names), 0.0);
    m.has.assign(static_cast<std::size_t>(b->names), 0);
    for (int i = 0; i < n; ++i) {
        const auto at = static_cast<std::size_t>(names[i]);
        if (at >= m.values.size()) continue;  // (an undeclared name: the caller declares first)
        m.values[at] = values[i];
        m.has[at] = 1;
    }
    if (b->loss > 0.0) {
        b->undrawn_count += static_cast<long>(m.receivers.size());
        b->undrawn.push_back(std::move(m));
    } else {
        b->in_flight.push_back(std::move(m));
    }
}

long dds_board_undrawn(const Board* b) { return b->undrawn_count; }

// Messages due by `cycle` arrive; `draws` holds dds_board_undrawn() uniform numbers (a receiver
// loses a message when its draw is below the loss probability).
void dds_board_deliver(Board* b, int cycle, const double* draws) {
    long at = 0;
    for (Message& m : b->undrawn) {
        std::vector<int> kept;
        for (int r : m.receivers)
            if (draws[at++] >= b->loss) kept.push_back(r);
        if (kept.empty()) continue;
        m.receivers = std::move(kept);
        b->in_flight.push_back(std::move(m));
    }
    b->undrawn.clear();
    b->undrawn_count = 0;
    while (!b->in_flight.empty() && b->in_flight.front().arrival <= cycle) {
        const Message& m = b->in_flight.front();
        if (b->present[static_cast<std::size_t>(m.sender)]) {
            for (int r : m.receivers) {
                if (!b->present[static_cast<std::size_t>(r)]) continue;
                Entry& e = b->entry(r, m.sender);
                e.full = true;
                e.arrival = m.arrival;
                e.values = m.values;
                e.has = m.has;
            }
        }
        b->in_flight.pop_front();
    }
}

// The dynamic vectors of `receiver` for the team names `names[0 .. n)`: the values of name i at
// out[i * cap ...], counts[i] of them (at most cap), from the fresh mates in mate order.
void dds_board_mates(const Board* b, int receiver, int cycle, const std::int32_t* names, int n, int cap,
                     double* out, std::int32_t* counts) {
    const Entry* row = &b->inbox[static_cast<std::size_t>(receiver * b->members)];
    for (int i = 0; i < n; ++i) counts[i] = 0;
    for (int s = 0; s < b->members; ++s) {
        const Entry& e = row[s];
        if (!b->fresh(e, s, cycle)) continue;
        for (int i = 0; i < n; ++i) {
            const auto at = static_cast<std::size_t>(names[i]);
            if (at < e.has.size() && e.has[at] && counts[i] < cap) out[i * cap + counts[i]++] = e.values[at];
        }
    }
}

// What `receiver` knows of its mates: for each fresh mate in mate order, its index and the cycle
// its message was sent; returns how many (at most members).
int dds_board_heard(const Board* b, int receiver, int cycle, std::int32_t* senders, std::int32_t* sent) {
    int count = 0;
    for (int s = 0; s < b->members; ++s) {
        const Entry& e = b->inbox[static_cast<std::size_t>(receiver * b->members + s)];
        if (!b->fresh(e, s, cycle)) continue;
        senders[count] = s;
        sent[count] = e.arrival - b->delay;
        ++count;
    }
    return count;
}

// The values of the latest message of `sender` that `receiver` holds: values[i] and has[i] for
// every team name i < cap; returns how many names the message row spans (0: none held).
int dds_board_message(const Board* b, int receiver, int sender, double* values, char* has, int cap) {
    const Entry& e = b->inbox[static_cast<std::size_t>(receiver * b->members + sender)];
    if (!e.full) return 0;
    const int n = static_cast<int>(e.values.size());
    for (int i = 0; i < cap; ++i) {
        values[i] = i < n ? e.values[static_cast<std::size_t>(i)] : 0.0;
        has[i] = i < n ? e.has[static_cast<std::size_t>(i)] : 0;
    }
    return n;
}

// The robot's states are not distributed any longer; what it sent and what it held is forgotten.
void dds_board_leave(Board* b, int robot) {
    b->present[static_cast<std::size_t>(robot)] = 0;
    for (int r = 0; r < b->members; ++r) b->entry(r, robot).full = false;
    for (int s = 0; s < b->members; ++s) b->entry(robot, s).full = false;
}

void dds_board_join(Board* b, int robot) {
    b->present[static_cast<std::size_t>(robot)] = 1;
    for (int s = 0; s < b->members; ++s) b->entry(robot, s).full = false;
}

// One cycle of every member in order: mates, controller cycle (its trace row written), public
// values published, command row (u, w, kick); an inactive member gets the zero command and is not
// run. Returns the index of the first member whose (u, w, kick) is not finite (it stops there), or
// -1 when all are.
int dds_team_cycle(Board* b, int cycle, const TeamMember* members, int n, const std::uint8_t* active,
                   std::int64_t trace_stride, double* commands) {
    for (int i = 0; i < n; ++i) {
        double* command = commands + 3 * i;
        if (!active[i]) {
            command[0] = command[1] = command[2] = 0.0;
            continue;
        }
        const TeamMember& m = members[i];
        dds_board_mates(b, i, cycle, m.names, m.n_public, m.team_size, m.mates, m.counts);
        auto* trace = reinterpret_cast<double*>(reinterpret_cast<char*>(m.trace) + trace_stride * cycle);
        reinterpret_cast<CycleFn>(m.cycle)(m.handle, m.inputs, m.mates, m.counts, m.actuators, m.public_values,
                                           trace);
        dds_board_publish(b, cycle, i, m.names, m.public_values, m.n_public);
        command[0] = m.actuators[m.u];
        command[1] = m.actuators[m.w];
        command[2] = m.actuators[m.kick];
        if (!(std::isfinite(command[0]) && std::isfinite(command[1]) && std::isfinite(command[2]))) return i;
    }
    return -1;
}

}  // extern "C"
