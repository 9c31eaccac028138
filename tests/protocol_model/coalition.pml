/* The agents' auction and coalition protocol (docs/allocation.md, docs/protocol.md) as a
 * Promela model for SPIN. docs/protocol.md, "The model", maps every part to the code.
 *
 * Three robots, two tasks: T0 needs one robot, T1 a coalition of two; every robot fits both.
 * The radio loses and reorders messages (each within a budget, so the search is finite;
 * reordering keeps each sender-to-receiver order, as every transport does), and one robot may
 * crash at any moment. It may also deliver a message twice (DUPS): every message carries its
 * sender's sequence number and the receiver drops one whose (sender, seq) it has seen
 * (first_time, as Beliefs::first_time) before any handler runs; -DNO_DEDUP leaves that out,
 * and the search must then find a violation. Costs are abstracted away: whoever may
 * announce, bid or be chosen by the code's rules may do so here in any order, so every cost
 * ranking is covered. Time is abstracted too: heartbeats, deadlines and failure detection are
 * actions that may happen at any point; the two timing facts the code relies on are stated
 * where they are used (FINISH and DETECT).
 *
 * Safety properties, checked as assertions (the same as tests/support/invariants' rules):
 *   final     nothing starts, stops or is achieved again after a task is achieved
 *   short     a coalition starts, and a task is achieved, only with reqno members, none of
 *             them known to have failed
 *   credited  a robot that crashed is never in a task_achieved
 *   agreed    when a coalition starts, every live member is committed to it (same task, same
 *             leader), so no robot is in two coalitions of one task
 */

#define NR 3          /* robots r0 r1 r2 */
#define NT 2          /* tasks T0 (reqno 1), T1 (reqno 2) */
#define NONE 255
#define ALL 7         /* bits of all robots */
#ifndef QSIZE
#define QSIZE 18      /* messages in flight */
#endif

#ifndef MAXAUC
#define MAXAUC 2      /* auctions each robot may open */
#endif
#ifndef LOSS
#define LOSS 1        /* messages the radio may lose */
#endif
#ifndef REORDER
#define REORDER 2     /* times it may deliver a later message first */
#endif
#ifndef RETX
#define RETX 2        /* heartbeat retransmissions (Award, Ready) in all */
#endif
#ifndef STATUSES
#define STATUSES 2    /* status broadcasts (heartbeats, keepalives) in all */
#endif
#ifndef CRASHES
#define CRASHES 1
#endif
#ifndef DUPS
#define DUPS 0        /* copies the radio may deliver */
#endif
#ifndef SEEN_WINDOW
#define SEEN_WINDOW 16  /* Beliefs::kSeenWindow (64 in the code; see first_time) */
#endif

/* The answers to an Announce of a task executed or achieved (on_announce): STATUS_REPLY, the
 * Status of a robot executing it; ACHIEVED_REPLY, the Achieved of a robot that knows it achieved. */
mtype = { ANNOUNCE, BID, AWARD, ACCEPT, DECLINE, READY, START, ACHIEVED, CANCEL, STOP, STATUS, STATUS_REPLY,
          ACHIEVED_REPLY, STATUS_EXEC };   /* STATUS_EXEC: a Status with executing set */

/* kind, task, from, to, members (or kept members of a re-recruit), auction id, the sender's
 * sequence number (Message::seq; 0 when DUPS is 0, as nothing then reads it) */
chan net = [QSIZE] of { mtype, byte, byte, byte, byte, byte, byte };

byte reqno[NT];

/* Agent::Commitment cur_ */
byte cur_t[NR], cur_auc[NR], cur_aid[NR], cur_lead[NR], cur_mem[NR], cur_ready[NR];
bool cur_started[NR];
/* Agent::OwnAuction (at most one open per robot) */
byte a_t[NR], a_id[NR], a_bids[NR], a_mem[NR], a_acc[NR], a_keep[NR], a_declined[NR];
bool a_awarding[NR];
byte aidc[NR];
/* Beliefs */
byte known_ach[NR];   /* tasks known achieved, bit per task */
byte heard[NR * NT];
byte coal[NR * NT];   /* the coalition believed to hold a task (0: open), bit per robot */
byte aw_from[NR * NT], aw_aid[NR * NT];  /* Agent::award_of_: the last Award heard per task */  /* Agent::heard_: auctioneers whose auction of a task is open, bit per robot */
byte presumed[NR];    /* robots presumed failed, bit per robot */
byte declined[NR * NT * NR];  /* Agent::declined_: auctions (bit per id) whose Award i declined, per task and auctioneer */
bool crashed[NR];
byte crashed_set;     /* the same, bit per robot */

/* Ghost state for the properties */
bool ach_emitted[NT];
byte k_, p_, more_;   /* loop and scratch variables of the inlines (all steps are atomic) */
byte budget_loss = LOSS, budget_reorder = REORDER, budget_retx = RETX, budget_crash = CRASHES, budget_status = STATUSES;
byte budget_dup = DUPS;
#if DUPS > 0
/* Agent::seq_, and each receiver's record of each sender (Beliefs::Peer::top, bits), by
 * receiver * NR + sender */
byte seqc[NR];
byte top_[NR * NR];
short seen_[NR * NR];
/* A copy is in flight. Once none is and none may come (budget_dup 0), every later arrival is
 * an original with a seq above its pair's top (each pair's order is kept), which first_time
 * accepts: the numbers and records change nothing from then on, so they are cleared and no
 * longer kept (states that differ only in them are one state). */
bool copy_left;
#define numbered (budget_dup > 0 || copy_left)
#endif
bool ft_;             /* first_time's answer */
byte j_;              /* hear_statuses' loop */
/* Messages in flight when robot r started its task, not yet taken off the radio: a task lasts
 * longer than the radio's worst delay, so they have arrived (or are lost) when it ends. A
 * message that was overtaken counts as taken off (so the finish may come a little early). */
byte before_start[NR];
/* The auctions open when robot i started (by i * NR + auctioneer: its id, 0 none): each closes
 * within an auction's lifetime, shorter than the task, so it has ended, and its Award has
 * arrived or is lost, when the task ends (auction_over). */
byte start_auc[NR * NR];
#define auction_over(i, J) (start_auc[i * NR + J] == 0 || \
  ((a_t[J] == NONE || a_id[J] != start_auc[i * NR + J]) && !(net ?? [AWARD, _, J, _, _, eval(start_auc[i * NR + J]), _])))
mtype hs_kind;

#define bit(r) (1 << (r))
#define has(set, r) (((set) >> (r)) & 1)
#define count(s) (((s) & 1) + (((s) >> 1) & 1) + (((s) >> 2) & 1))
/* leader_of(): the auctioneer if a member, else the lowest member */
#define lowest(s) (has(s, 0) -> 0 : (has(s, 1) -> 1 : 2))
#define leader_of(auc, s) (has(s, auc) -> auc : lowest(s))
/* a message of this kind addressed to robot r is in flight (eval: a bare variable in a poll
 * matches any value) */
#define inbound(r, k) (net ?? [k, _, _, eval(r), _, _, _])

/* Agent::send: the next sequence number of the sender (a broadcast's copies share one) */
#if DUPS > 0
#define next_seq(f) if :: numbered -> seqc[f]++; assert(seqc[f] < 255); sq_ = seqc[f] :: else -> sq_ = 0 fi
#else
#define next_seq(f) sq_ = 0
#endif
byte sq_;

inline put(s_kind, s_t, s_from, s_to, s_mem, s_aid) {
  assert(nfull(net));   /* QSIZE bounds the model, not the radio: raise it if this fails */
  net!s_kind, s_t, s_from, s_to, s_mem, s_aid, sq_
}

inline send(s_kind, s_t, s_from, s_to, s_mem, s_aid) {
  next_seq(s_from);
  put(s_kind, s_t, s_from, s_to, s_mem, s_aid);
  sq_ = 0
}

inline broadcast(b_kind, b_t, b_from, b_mem, b_aid) {
  next_seq(b_from);
  for (k_ : 0 .. NR - 1) {
    if
    :: k_ != b_from -> put(b_kind, b_t, b_from, k_, b_mem, b_aid)
    :: else -> skip
    fi
  }
  k_ = 0; sq_ = 0
}

/* Beliefs::first_time(sender, seq) as robot r runs it on every message before any handler:
 * true the first time; a seq more than SEEN_WINDOW below the highest seen counts as seen.
 * The model keeps each sender-to-receiver order, so only a copy arrives with a seq at or
 * below the highest seen: the window's size changes nothing here. -DNO_DEDUP: every message
 * is taken as new (the drop forgotten), which the search must catch. */
inline first_time(f_r, f_s, f_q) {
#if DUPS > 0 && !defined(NO_DEDUP) && defined(TOP_ONLY)
  ft_ = !numbered || f_q > top_[f_r * NR + f_s];
  if :: ft_ && numbered -> top_[f_r * NR + f_s] = f_q :: !ft_ -> copy_left = false :: else -> skip fi;
  if
  :: !numbered -> for (p_ : 0 .. NR * NR - 1) { top_[p_] = 0 }; p_ = 0; seqc[0] = 0; seqc[1] = 0; seqc[2] = 0
  :: else -> skip
  fi
#elif DUPS > 0 && !defined(NO_DEDUP)
  ft_ = false;
  if
  :: !numbered -> ft_ = true
  :: numbered && f_q + SEEN_WINDOW <= top_[f_r * NR + f_s] -> skip   /* older than the window */
  :: numbered && f_q + SEEN_WINDOW > top_[f_r * NR + f_s] && f_q > top_[f_r * NR + f_s] ->
     if
     :: f_q - top_[f_r * NR + f_s] >= SEEN_WINDOW -> seen_[f_r * NR + f_s] = 0
     :: else ->   /* slide: the slots of top+1 .. seq-1 stand for new numbers, none seen yet */
        for (p_ : top_[f_r * NR + f_s] + 1 .. f_q - 1) {
          seen_[f_r * NR + f_s] = seen_[f_r * NR + f_s] & ~(1 << (p_ % SEEN_WINDOW))
        };
        p_ = 0
     fi;
     top_[f_r * NR + f_s] = f_q;
     seen_[f_r * NR + f_s] = seen_[f_r * NR + f_s] | (1 << (f_q % SEEN_WINDOW)); ft_ = true
  :: else ->
     if
     :: (seen_[f_r * NR + f_s] >> (f_q % SEEN_WINDOW)) & 1 -> copy_left = false   /* the copy, dropped */
     :: else -> seen_[f_r * NR + f_s] = seen_[f_r * NR + f_s] | (1 << (f_q % SEEN_WINDOW)); ft_ = true
     fi
  fi;
  if
  :: !numbered -> for (p_ : 0 .. NR * NR - 1) { top_[p_] = 0; seen_[p_] = 0 }; p_ = 0;
     seqc[0] = 0; seqc[1] = 0; seqc[2] = 0
  :: else -> skip
  fi
#else
  ft_ = true
#endif
}

inline drop_commitment(dc_i) {
  start_auc[dc_i * NR] = 0; start_auc[dc_i * NR + 1] = 0; start_auc[dc_i * NR + 2] = 0;
  cur_t[dc_i] = NONE; cur_auc[dc_i] = NONE; cur_aid[dc_i] = 0; cur_lead[dc_i] = NONE;
  cur_mem[dc_i] = 0; cur_ready[dc_i] = 0; cur_started[dc_i] = false
}

inline end_auction(ea_i) {
  a_t[ea_i] = NONE; a_id[ea_i] = 0; a_bids[ea_i] = 0; a_mem[ea_i] = 0; a_acc[ea_i] = 0; a_keep[ea_i] = 0;
  a_declined[ea_i] = 0; a_awarding[ea_i] = false
}

inline commit(c_i, c_t, c_auc, c_aid, c_mem) {
  cur_t[c_i] = c_t; cur_auc[c_i] = c_auc; cur_aid[c_i] = c_aid; cur_mem[c_i] = c_mem;
  cur_lead[c_i] = leader_of(c_auc, c_mem); cur_ready[c_i] = 0; cur_started[c_i] = false;
  if
  :: cur_lead[c_i] == c_i -> cur_ready[c_i] = bit(c_i)   /* in place at once: the leader counts itself */
  :: else -> send(READY, c_t, c_i, cur_lead[c_i], 0, 0)
  fi
}

/* Agent::formed(): every member accepted; the auction is over. */
inline formed(f_i) {
  if
  :: cur_t[f_i] == a_t[f_i] -> cur_mem[f_i] = a_mem[f_i]
  :: else -> skip
  fi;
  end_auction(f_i)
}

/* Agent::close_auction() / on_reply()'s refill: choose members among the bids (any cost order). */
inline pick_members(pm_i, pm_t, pm_need, pm_pool, pm_chosen) {
  pm_chosen = 0;
  for (p_ : 0 .. NR - 1) {
    if
    :: count(pm_chosen) < pm_need && has(pm_pool, p_) -> if :: pm_chosen = pm_chosen | bit(p_) :: skip fi
    :: else -> skip
    fi
  }
  p_ = 0
}

/* Agent::lost_member(): robot r is presumed failed by i. */
inline lost_member(lm_i, lm_r) {
  a_bids[lm_i] = a_bids[lm_i] & ~bit(lm_r);
  if
  :: a_t[lm_i] != NONE && a_awarding[lm_i] && has(a_mem[lm_i], lm_r) && !has(a_acc[lm_i], lm_r) ->
     /* an award it never answered counts as declined: treated as a decline below */
     a_mem[lm_i] = a_mem[lm_i] & ~bit(lm_r); a_declined[lm_i] = a_declined[lm_i] | bit(lm_r)
  :: else -> skip
  fi;
  if
#ifndef KEEP_LOST_MEMBER  /* -DKEEP_LOST_MEMBER: the coalition goes on with the lost member, which the check must catch */
  :: cur_t[lm_i] != NONE && has(cur_mem[lm_i], lm_r) ->
#else
  :: false ->
#endif
     cur_mem[lm_i] = cur_mem[lm_i] & ~bit(lm_r);
     cur_ready[lm_i] = cur_ready[lm_i] & ~bit(lm_r);
     if
     :: cur_lead[lm_i] == lm_r || cur_auc[lm_i] == lm_r -> cur_lead[lm_i] = lowest(cur_mem[lm_i]); cur_auc[lm_i] = cur_lead[lm_i];
        if :: cur_lead[lm_i] == lm_i -> cur_ready[lm_i] = cur_ready[lm_i] | bit(lm_i) :: else -> skip fi
     :: else -> skip
     fi;
     if
     :: cur_lead[lm_i] == lm_i ->
        if
        :: cur_started[lm_i] -> assert(!ach_emitted[cur_t[lm_i]]); cur_started[lm_i] = false  /* task_stopped */
        :: else -> skip
        fi;
        /* recruit(): re-recruit with the members left (a fresh auction id) */
        if
        :: a_t[lm_i] == NONE && aidc[lm_i] < MAXAUC + 1 ->
           aidc[lm_i]++; a_t[lm_i] = cur_t[lm_i]; a_id[lm_i] = aidc[lm_i]; a_keep[lm_i] = cur_mem[lm_i]; a_bids[lm_i] = 0;
           a_awarding[lm_i] = false; a_declined[lm_i] = 0;
           broadcast(ANNOUNCE, cur_t[lm_i], lm_i, cur_mem[lm_i], a_id[lm_i])
        :: else -> skip
        fi
     :: else -> skip
     fi
  :: else -> skip
  fi
}

/* A task learned achieved from a Status: Agent::drop_task */
inline status_achieved(sa_i, sa_t) {
  heard[sa_i * NT + sa_t] = 0;
  if :: cur_t[sa_i] == sa_t -> drop_commitment(sa_i) :: else -> skip fi;
  if :: a_t[sa_i] == sa_t -> end_auction(sa_i) :: else -> skip fi
}

inline handle(h_i, h_kind, h_t, h_from, h_mem, h_aid) {
  if
  :: has(known_ach[h_i], h_t) && h_kind == ANNOUNCE -> send(ACHIEVED_REPLY, h_t, h_i, h_from, 0, 0)
  :: has(known_ach[h_i], h_t) && h_kind != ANNOUNCE && h_kind != ACHIEVED && h_kind != ACHIEVED_REPLY ->
     skip   /* achieved is final: ignored */
  :: else ->
  if
  :: h_kind == ANNOUNCE ->
     heard[h_i * NT + h_t] = heard[h_i * NT + h_t] | bit(h_from);
     if
     :: cur_t[h_i] == h_t && cur_lead[h_i] == h_from && has(h_mem, h_i) ->
        /* our leader regathers: wait for the newcomers */
        cur_started[h_i] = false; cur_mem[h_i] = h_mem; send(READY, h_t, h_i, h_from, 0, 0)
     :: cur_t[h_i] == h_t && cur_started[h_i] && cur_lead[h_i] != h_from ->
        /* executing it: tell the announcer, who withdraws (on_status) */
        send(STATUS_REPLY, h_t, h_i, h_from, cur_mem[h_i], known_ach[h_i])
     :: else ->
        /* same-task conflict: a re-recruit beats a fresh auction, then the lower id (costs equal) */
        if
        :: a_t[h_i] == h_t && !a_awarding[h_i] && (h_mem != 0 || h_from < h_i) && a_keep[h_i] == 0 ->
           broadcast(CANCEL, h_t, h_i, 0, a_id[h_i]); end_auction(h_i)
        :: a_t[h_i] == h_t && !a_awarding[h_i] && h_mem == 0 && (a_keep[h_i] != 0 || h_from > h_i) ->
           /* ours wins: the other may have missed our announce, so it hears it again from us */
           send(ANNOUNCE, h_t, h_i, h_from, a_keep[h_i], a_id[h_i])
        :: else -> skip
        fi;
        if
        :: cur_t[h_i] == NONE && a_t[h_i] == NONE && !has(h_mem, h_i) -> send(BID, h_t, h_i, h_from, 0, h_aid)
        :: else -> skip
        fi
     fi
  :: h_kind == BID ->
     if
     :: a_t[h_i] == h_t && a_id[h_i] == h_aid && !a_awarding[h_i] -> a_bids[h_i] = a_bids[h_i] | bit(h_from)
     :: else -> skip
     fi
  :: h_kind == AWARD ->
     heard[h_i * NT + h_t] = heard[h_i * NT + h_t] & ~bit(h_from);
     coal[h_i * NT + h_t] = h_mem; aw_from[h_i * NT + h_t] = h_from; aw_aid[h_i * NT + h_t] = h_aid;
     if
     :: !has(h_mem, h_i) ->
        /* replaced, or awarded elsewhere */
        if
        :: cur_t[h_i] == h_t && cur_auc[h_i] == h_from && cur_aid[h_i] == h_aid && !cur_started[h_i] -> drop_commitment(h_i)
        :: else -> skip
        fi;
        if
        :: a_t[h_i] == h_t && !a_awarding[h_i] && a_keep[h_i] == 0 -> broadcast(CANCEL, h_t, h_i, 0, a_id[h_i]); end_auction(h_i)
        :: else -> skip
        fi
#ifndef FORGET_DECLINES  /* -DFORGET_DECLINES: the protocol before the fix, which the CI check must catch */
     :: has(h_mem, h_i) && has(declined[(h_i * NT + h_t) * NR + h_from], h_aid) ->
        /* an auction whose Award it declined (a retransmission sent before the decline arrived):
         * its auctioneer has replaced it and never takes it back, so it declines again */
        send(DECLINE, h_t, h_i, h_from, 0, h_aid)
#endif
     :: else ->
        if
        :: cur_t[h_i] == h_t && (cur_auc[h_i] == h_from || cur_lead[h_i] == h_from) ->
           cur_mem[h_i] = h_mem; send(ACCEPT, h_t, h_i, h_from, 0, h_aid)
        :: else ->
           if
           :: a_t[h_i] == h_t && !a_awarding[h_i] && a_keep[h_i] == 0 -> broadcast(CANCEL, h_t, h_i, 0, a_id[h_i]); end_auction(h_i)
           :: else -> skip
           fi;
           if
           :: cur_t[h_i] == NONE && a_t[h_i] == NONE -> commit(h_i, h_t, h_from, h_aid, h_mem); send(ACCEPT, h_t, h_i, h_from, 0, h_aid)
           :: else ->
              declined[(h_i * NT + h_t) * NR + h_from] = declined[(h_i * NT + h_t) * NR + h_from] | bit(h_aid);
              send(DECLINE, h_t, h_i, h_from, 0, h_aid)
           fi
        fi
     fi
  :: h_kind == ACCEPT || h_kind == DECLINE ->
     if
     :: a_t[h_i] == h_t && a_id[h_i] == h_aid && a_awarding[h_i] && has(a_mem[h_i], h_from) ->
        if
        :: h_kind == ACCEPT ->
           a_acc[h_i] = a_acc[h_i] | bit(h_from);
           if :: a_acc[h_i] == a_mem[h_i] -> formed(h_i) :: else -> skip fi
        :: else ->
           a_mem[h_i] = a_mem[h_i] & ~bit(h_from); a_declined[h_i] = a_declined[h_i] | bit(h_from);
           pick_members(h_i, h_t, reqno[h_t] - count(a_mem[h_i]), a_bids[h_i] & ~a_mem[h_i] & ~a_declined[h_i] & ~presumed[h_i], more_);
           if
           :: count(a_mem[h_i]) + count(more_) < reqno[h_t] ->
              broadcast(CANCEL, h_t, h_i, 0, a_id[h_i]);
              if
              :: cur_t[h_i] == h_t && cur_auc[h_i] == h_i && a_keep[h_i] == 0 -> drop_commitment(h_i)
              :: else -> skip
              fi;
              end_auction(h_i)
           :: else ->
              a_mem[h_i] = a_mem[h_i] | more_;
              if :: cur_t[h_i] == h_t -> cur_mem[h_i] = a_mem[h_i] :: else -> skip fi;
              broadcast(AWARD, h_t, h_i, a_mem[h_i], a_id[h_i]);
              if :: a_acc[h_i] == a_mem[h_i] -> formed(h_i) :: else -> skip fi
           fi;
           more_ = 0
        fi
     :: else -> skip
     fi
  :: h_kind == READY ->
     if
     :: cur_t[h_i] == h_t && cur_lead[h_i] == h_i && has(cur_mem[h_i], h_from) -> cur_ready[h_i] = cur_ready[h_i] | bit(h_from)
     :: else -> skip
     fi
  :: h_kind == START ->
     coal[h_i * NT + h_t] = h_mem;
     if
     :: cur_t[h_i] == h_t && cur_lead[h_i] == h_from -> cur_started[h_i] = true; cur_mem[h_i] = h_mem
     :: else -> skip
     fi
  :: h_kind == STOP ->
     if
     :: cur_t[h_i] == h_t && cur_lead[h_i] == h_from -> drop_commitment(h_i); coal[h_i * NT + h_t] = 0
     :: cur_t[h_i] != h_t && has(coal[h_i * NT + h_t], h_from) -> coal[h_i * NT + h_t] = 0
     :: else -> skip
     fi
  :: h_kind == STATUS || h_kind == STATUS_EXEC || h_kind == STATUS_REPLY ->
     /* Agent::on_status: the achieved list (in aid), then the sender's commitment */
     known_ach[h_i] = known_ach[h_i] | h_aid;
     if :: has(h_aid, 0) -> status_achieved(h_i, 0) :: else -> skip fi;
     if :: has(h_aid, 1) -> status_achieved(h_i, 1) :: else -> skip fi;
     if
     :: h_t != NONE && !has(known_ach[h_i], h_t) ->
        if
        :: cur_t[h_i] == h_t && !has(cur_mem[h_i], h_from) && !has(h_mem, h_i) && h_mem != 0 && cur_lead[h_i] == h_i ->
           /* two coalitions hold the task: the one with the lower lowest member goes on (costs equal) */
           if
           :: lowest(h_mem) < lowest(cur_mem[h_i]) ->
              if :: cur_started[h_i] -> assert(!ach_emitted[h_t]) :: else -> skip fi;   /* final */
              printf("r%d stops T%d: duplicate of r%d's coalition\n", h_i, h_t, h_from);
              broadcast(STOP, h_t, h_i, cur_mem[h_i], 0);
              drop_commitment(h_i);
              if :: a_t[h_i] == h_t -> end_auction(h_i) :: else -> skip fi;
              coal[h_i * NT + h_t] = h_mem
           :: else -> skip
           fi
        :: else ->
           if
           :: a_t[h_i] == h_t && a_keep[h_i] == 0 && !a_awarding[h_i] && h_kind != STATUS ->
              /* a fresh auction for a task someone executes is withdrawn */
              broadcast(CANCEL, h_t, h_i, 0, a_id[h_i]); end_auction(h_i)
           :: else -> skip
           fi;
           if :: coal[h_i * NT + h_t] == 0 && cur_t[h_i] != h_t -> coal[h_i * NT + h_t] = h_mem :: else -> skip fi
        fi
     :: else -> skip
     fi
  :: h_kind == ACHIEVED || h_kind == ACHIEVED_REPLY ->
     known_ach[h_i] = known_ach[h_i] | bit(h_t);
     heard[h_i * NT + h_t] = 0;
     if :: cur_t[h_i] == h_t -> drop_commitment(h_i) :: else -> skip fi;
     if :: a_t[h_i] == h_t -> end_auction(h_i) :: else -> skip fi
  :: h_kind == CANCEL ->
     heard[h_i * NT + h_t] = heard[h_i * NT + h_t] & ~bit(h_from);
     if
     :: cur_t[h_i] == h_t && cur_auc[h_i] == h_from && cur_aid[h_i] == h_aid && !cur_started[h_i] -> drop_commitment(h_i)
     :: else -> skip
     fi;
     /* the coalition its Award announced is void (a re-recruit's Cancel leaves the kept one) */
     if
     :: (aw_from[h_i * NT + h_t] == h_from && aw_aid[h_i * NT + h_t] == h_aid) || has(coal[h_i * NT + h_t], h_from) ->
        if
        :: h_mem != 0 -> coal[h_i * NT + h_t] = h_mem
        :: h_mem == 0 && cur_t[h_i] != h_t -> coal[h_i * NT + h_t] = 0
        :: else -> skip
        fi
     :: else -> skip
     fi
  fi
  fi
}

/* Robot hs_to hears hs_from's Status as it is now (Agent::own_status: the commitment, executing
 * or not, and the achieved list), or it is lost (within the loss budget). */
inline hear_status(hs_to, hs_from) {
  if
  :: cur_t[hs_from] != NONE && cur_started[hs_from] -> hs_kind = STATUS_EXEC
  :: else -> hs_kind = STATUS
  fi;
  if
  :: true -> handle(hs_to, hs_kind, cur_t[hs_from], hs_from, cur_mem[hs_from], known_ach[hs_from])
  :: budget_loss > 0 -> budget_loss--; printf("  lost: STATUS r%d -> r%d\n", hs_from, hs_to)
  fi;
  hs_kind = 0
}

/* The keepalives of a failure_timeout: robot hs_i hears a Status of every live robot (each
 * robot broadcasts one at least every failure_timeout / 3, Agent::keepalive_period). */
inline hear_statuses(hs_i) {
  for (j_ : 0 .. NR - 1) {
    if
    :: j_ != hs_i && !crashed[j_] -> hear_status(hs_i, j_)
    :: else -> skip
    fi
  };
  j_ = 0
}

/* The radio: delivers any message in flight (rotating the queue reorders) or loses one, each
 * within its budget. A message to a crashed robot is lost. */
active proctype Radio() {
  mtype kind; byte t, from, to, mem, aid, seq;
end:  /* the radio idle, and below every robot with nothing to do, is a valid end (quiescence) */
  do
  :: atomic { nempty(net) -> net?kind, t, from, to, mem, aid, seq;
       for (j_ : 0 .. NR - 1) { if :: before_start[j_] > 0 -> before_start[j_]-- :: else -> skip fi }; j_ = 0;
       if
       :: true -> skip
       /* delivered, and a copy of it later (after any later message of the same pair) */
       :: budget_dup > 0 && nfull(net) -> budget_dup--; net!kind, t, from, to, mem, aid, seq;
#if DUPS > 0
          copy_left = true;
#endif
          printf("  copied: %e r%d -> r%d T%d seq %d\n", kind, from, to, t, seq)
       :: budget_loss > 0 -> budget_loss--; printf("  lost: %e r%d -> r%d T%d\n", kind, from, to, t); goto done
       /* a later message overtakes this one; one sender's messages to one receiver keep their
        * order (every transport keeps it, docs/protocol.md), so only across pairs */
       :: budget_reorder > 0 && nfull(net) && !(net ?? [_, _, eval(from), eval(to), _, _, _]) ->
          budget_reorder--; net!kind, t, from, to, mem, aid, seq; goto done
       fi;
       if
       :: !crashed[to] -> first_time(to, from, seq);
          if
          :: ft_ -> printf("  %e r%d -> r%d T%d members %d auction %d\n", kind, from, to, t, mem, aid);
             handle(to, kind, t, from, mem, aid)
          :: else -> printf("  dropped as seen: %e r%d -> r%d seq %d\n", kind, from, to, seq)
          fi;
          ft_ = false
       :: else -> skip
       fi;
done:  kind = 0; t = 0; from = 0; to = 0; mem = 0; aid = 0; seq = 0 }
  od
}

#define ANNOUNCE_ACTION(T) \
  :: atomic { !crashed[i] && cur_t[i] == NONE && a_t[i] == NONE && aidc[i] < MAXAUC && \
              !has(known_ach[i], T) && heard[i * NT + T] == 0 && coal[i * NT + T] == 0 -> \
       aidc[i]++; a_t[i] = T; a_id[i] = aidc[i]; a_bids[i] = 0; a_keep[i] = 0; a_declined[i] = 0; \
       a_awarding[i] = false; \
       printf("r%d announces T%d (auction %d)\n", i, T, a_id[i]); \
       broadcast(ANNOUNCE, T, i, 0, a_id[i]) }

/* An auction heard whose end never arrived is forgotten after failure_timeout, which is
 * longer than an auction lasts plus the radio's delay: by then the auction is over (or its
 * auctioneer crashed), everything it sent about it has arrived (anywhere) or is lost, and a
 * Status of every live robot sent since has arrived or is lost (hear_statuses). */
#define FORGET_ACTION(T, K) \
  :: atomic { !crashed[i] && has(heard[i * NT + T], K) && (a_t[K] != T || crashed[K]) && \
              !(net ?? [_, T, K, _, _, _, _]) -> heard[i * NT + T] = heard[i * NT + T] & ~bit(K); \
       hear_statuses(i) }

/* Failure detection: silence for failure_timeout (Agent::check_timeouts). The failure
 * timeout exceeds the radio's worst delay plus a keepalive period, so only a crashed robot is
 * presumed failed, and only once everything it sent before crashing has arrived (anywhere) or
 * is lost, and a Status of every live robot sent since has arrived or is lost (hear_statuses). */
#define DETECT_ACTION(K) \
  :: atomic { !crashed[i] && K != i && crashed[K] && !has(presumed[i], K) && !(net ?? [_, _, K, _, _, _, _]) -> \
       hear_statuses(i); \
       presumed[i] = presumed[i] | bit(K); printf("r%d presumes r%d failed\n", i, K); \
       heard[i * NT] = heard[i * NT] & ~bit(K); heard[i * NT + 1] = heard[i * NT + 1] & ~bit(K); \
       coal[i * NT] = coal[i * NT] & ~bit(K); coal[i * NT + 1] = coal[i * NT + 1] & ~bit(K); \
       lost_member(i, K) }

/* One robot's own steps: the decisions of its tick and heartbeat. */
proctype Robot(byte i) {
  byte t, chosen, k;
end:
  do
  /* DPTSS chose T: announce it (Agent::decide -> open_auction); one alternative per task and,
   * below, per robot, each enabled only when it changes something (no idle steps to explore) */
  ANNOUNCE_ACTION(0)
  ANNOUNCE_ACTION(1)
  /* The auction's deadline: award the best bids and self, or cancel (Agent::close_auction) */
  /* The deadline is a round trip at least: its own announce has reached every robot (or is
   * lost), and every announce, bid and answer sent to i before it has arrived or is lost
   * (docs/allocation.md, auction windows). */
  :: atomic { !crashed[i] && a_t[i] != NONE && !a_awarding[i] && !inbound(i, ANNOUNCE) && !inbound(i, BID) &&
              !inbound(i, STATUS_REPLY) && !inbound(i, ACHIEVED_REPLY) && !(net ?? [ANNOUNCE, _, eval(i), _, _, _, _]) ->
       t = a_t[i];
       k = a_bids[i] & ~presumed[i] & ~a_keep[i];
       if :: a_keep[i] == 0 && cur_t[i] == NONE -> k = k | bit(i) :: else -> skip fi;
       pick_members(i, t, reqno[t] - count(a_keep[i]), k, chosen);
       if
       :: count(a_keep[i]) + count(chosen) < reqno[t] ->
          broadcast(CANCEL, t, i, 0, a_id[i]); end_auction(i)
       :: else ->
          a_awarding[i] = true; a_mem[i] = a_keep[i] | chosen; a_acc[i] = a_keep[i];
          printf("r%d awards T%d (auction %d) to members %d\n", i, t, a_id[i], a_mem[i]);
          if
          :: has(chosen, i) -> a_acc[i] = a_acc[i] | bit(i); commit(i, t, i, a_id[i], a_mem[i])
          :: else -> skip
          fi;
          if :: cur_t[i] == t && cur_lead[i] == i -> cur_mem[i] = a_mem[i] :: else -> skip fi;
          coal[i * NT + t] = a_mem[i];
          broadcast(AWARD, t, i, a_mem[i], a_id[i]);
          if :: a_acc[i] == a_mem[i] -> formed(i) :: else -> skip fi
       fi;
       t = 0; chosen = 0; k = 0 }
  /* A heartbeat's Status: position aside, the commitment and every task known achieved */
  :: atomic { !crashed[i] && budget_status > 0 ->
       budget_status--;
       if
       :: cur_t[i] != NONE && cur_started[i] -> broadcast(STATUS_EXEC, cur_t[i], i, cur_mem[i], known_ach[i])
       :: cur_t[i] != NONE && !cur_started[i] -> broadcast(STATUS, cur_t[i], i, cur_mem[i], known_ach[i])
       :: else -> broadcast(STATUS, NONE, i, 0, known_ach[i])
       fi }
  /* Heartbeat retransmissions: an unanswered Award, a Ready not followed by Start */
  :: atomic { !crashed[i] && budget_retx > 0 && a_t[i] != NONE && a_awarding[i] ->
       budget_retx--; broadcast(AWARD, a_t[i], i, a_mem[i], a_id[i]) }
  :: atomic { !crashed[i] && budget_retx > 0 && cur_t[i] != NONE && !cur_started[i] && cur_lead[i] != i ->
       budget_retx--; send(READY, cur_t[i], i, cur_lead[i], 0, 0) }
  /* The leader starts once every member is ready and nobody is being recruited (maybe_start) */
  :: atomic { !crashed[i] && cur_t[i] != NONE && cur_lead[i] == i && !cur_started[i] && a_t[i] != cur_t[i] &&
              count(cur_mem[i]) >= reqno[cur_t[i]] && (cur_ready[i] & cur_mem[i]) == cur_mem[i] ->
       assert(!ach_emitted[cur_t[i]]);                              /* final */
       assert((cur_mem[i] & presumed[i]) == 0);                     /* short */
       k = 0;
       for (k : 0 .. NR - 1) {                                      /* agreed */
         if
         :: has(cur_mem[i], k) && !crashed[k] -> assert(cur_t[k] == cur_t[i] && cur_lead[k] == i)
         :: else -> skip
         fi
       };
       k = 0;
       cur_started[i] = true; before_start[i] = len(net);
       for (k : 0 .. NR - 1) {
         if :: a_t[k] != NONE -> start_auc[i * NR + k] = a_id[k] :: else -> start_auc[i * NR + k] = 0 fi
       };
       k = 0;
       printf("r%d starts T%d with members %d\n", i, cur_t[i], cur_mem[i]);
       broadcast(START, cur_t[i], i, cur_mem[i], 0) }
  /* The leader's execution ends: achieved. A task lasts longer than failure_timeout, so a
   * member that crashed during it has been presumed failed by then (the guard), and the
   * keepalives of that time have gone both ways between the leader and every live robot
   * (each may be lost): a duplicate coalition is resolved (on_status) before it ends; and
   * whatever was in flight when it started has arrived or is lost (before_start), and so have
   * the Awards of the auctions open then (auction_over). */
  :: atomic { !crashed[i] && cur_t[i] != NONE && cur_lead[i] == i && cur_started[i] && before_start[i] == 0 &&
              auction_over(i, 0) && auction_over(i, 1) && auction_over(i, 2) &&
              (cur_mem[i] & crashed_set & ~presumed[i]) == 0 ->
       for (j_ : 0 .. NR - 1) {
         if
         :: j_ != i && !crashed[j_] -> hear_status(j_, i)
         :: else -> skip
         fi
       };
       j_ = 0;
       hear_statuses(i);
       if
       :: cur_t[i] != NONE && cur_lead[i] == i && cur_started[i] && (cur_mem[i] & crashed_set & ~presumed[i]) == 0 ->
       assert(!ach_emitted[cur_t[i]]);                              /* final */
       assert(count(cur_mem[i]) >= reqno[cur_t[i]]);                /* short */
       assert((cur_mem[i] & crashed_set) == 0);                     /* credited */
       ach_emitted[cur_t[i]] = true;
       printf("r%d achieves T%d with members %d\n", i, cur_t[i], cur_mem[i]);
       known_ach[i] = known_ach[i] | bit(cur_t[i]);
       broadcast(ACHIEVED, cur_t[i], i, cur_mem[i], 0);
       if :: a_t[i] == cur_t[i] -> end_auction(i) :: else -> skip fi;
       drop_commitment(i)
       :: else -> skip   /* it stopped: the statuses showed a duplicate that goes on */
       fi }
  FORGET_ACTION(0, 0) FORGET_ACTION(0, 1) FORGET_ACTION(0, 2)
  FORGET_ACTION(1, 0) FORGET_ACTION(1, 1) FORGET_ACTION(1, 2)
  /* A crash: the robot stops for good */
  :: atomic { !crashed[i] && budget_crash > 0 -> budget_crash--; crashed[i] = true; printf("r%d crashes\n", i); crashed_set = crashed_set | bit(i) }
  DETECT_ACTION(0) DETECT_ACTION(1) DETECT_ACTION(2)
  od
}

init {
  byte i;
  atomic {
    reqno[0] = 1; reqno[1] = 2;
    for (i : 0 .. NR - 1) {
      drop_commitment(i); end_auction(i); aidc[i] = 0; known_ach[i] = 0; presumed[i] = 0; crashed[i] = false;
      heard[i * NT] = 0; heard[i * NT + 1] = 0; coal[i * NT] = 0; coal[i * NT + 1] = 0;
      aw_from[i * NT] = NONE; aw_from[i * NT + 1] = NONE
    };
    run Robot(0); run Robot(1); run Robot(2)
  }
}
