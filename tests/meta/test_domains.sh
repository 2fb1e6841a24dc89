#!/usr/bin/env bash
# The one rule for the DDS domains of tests: each is a number in 100..232 that one test source
# owns (a file may reuse its own, for tests it runs one at a time), never in the range a run
# without --domain draws from its process id (1..99, zone_sim/distributed/cosim_link.cc), so
# two tests running side by side under ctest -j, or a test beside a developer's run, never share
# a domain. Domains at 233 and above appear only as values a test expects to be refused.
#   test_domains.sh SOURCE_DIR
set -euo pipefail
cd "$1"
# file:number for every way a test names its domain.
# The positional forms too: a script's last argument after its it_* folder, interop's cases.
found=$(grep -rnoE '(kDomain = |-DDOMAIN=|domain_id = |PLUGTHERM_DOMAIN_ID=|"(lan|discovery_client) [a-z-]* ?|"(edge|trainer|house) |--domain",? "?|/it_[a-z_]+ )[0-9]{2,3}' \
          tests core edge_agent trainer_service dashboard_cli zone_sim --include='*.cc' --include='*.sh' --include='*.txt' --include='*.cmake' \
        | grep -v '^tests/bench/' | sed -E 's/^([^:]+):[0-9]+:.*[^0-9]([0-9]{2,3})$/\1 \2/' | sort -u)
status=0
while read -r file domain; do
  [[ -z $file ]] && continue
  if ((domain >= 233)); then continue; fi
  if ((domain < 100)); then echo "test_domains: $file uses domain $domain, inside the pid-derived range 1..99"; status=1; fi
done <<< "$found"
dups=$(awk '$2 < 233 {print $2}' <<< "$found" | sort | uniq -d)
for d in $dups; do
  echo "test_domains: domain $d is used by more than one test source: $(awk -v d="$d" '$2 == d {printf "%s ", $1}' <<< "$found")"
  status=1
done
echo "test_domains: $(awk '$2 < 233' <<< "$found" | wc -l) domains in $(awk '$2 < 233 {print $1}' <<< "$found" | sort -u | wc -l) test sources checked"
exit $status
