# texbench's frame-time gate as a GitLab CI job (docs/commands/gate.md): a merge request's head
# measured against the commit it branched from, on the same runner, both at once (--duet: a CPU
# each; turns where a neighbour holds the CPUs as it starts), by scripts/gate;
# the markdown verdict in the job log, as an artifact linked from the merge request, and as a
# note on it when TEXBENCH_GATE_TOKEN (a project access token with the api scope) is set; the
# job fails when compare exits 1. Include it from .gitlab-ci.yml.
texbench-gate:
  image: debian:12
  rules:
    - if: $CI_PIPELINE_SOURCE == "merge_request_event"
  variables:
    GIT_DEPTH: 0                  # a full clone: the base is built from it
  cache:
    key: texbench-gate-$CI_MERGE_REQUEST_DIFF_BASE_SHA
    paths:
      - build/gate                # the base's build, by commit
  before_script:
    - apt-get update && apt-get install -y git curl
    - scripts/setup
  script:
    - status=0
    - scripts/gate --out gate "$CI_MERGE_REQUEST_DIFF_BASE_SHA" quick || status=$?
    - |
      if [ -f gate/summary.md ] && [ -n "${TEXBENCH_GATE_TOKEN:-}" ]; then
        curl --silent --show-error --fail --request POST --header "PRIVATE-TOKEN: $TEXBENCH_GATE_TOKEN" \
          --data-urlencode "body@gate/summary.md" \
          "$CI_API_V4_URL/projects/$CI_PROJECT_ID/merge_requests/$CI_MERGE_REQUEST_IID/notes" >/dev/null
      fi
    - exit "$status"
  artifacts:
    when: always
    expose_as: texbench gate
    paths:
      - gate/
