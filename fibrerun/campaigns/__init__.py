"""Campaigns: YAML series of scenes expanded into jobs, run on dask, stored as Parquet."""

from fibrerun.campaigns.execute import CampaignRun, run_campaign, run_campaigns
from fibrerun.campaigns.spec import Campaign, Job, load_campaign
from fibrerun.campaigns.store import ResultStore, status_report

__all__ = [
    "Campaign",
    "CampaignRun",
    "Job",
    "ResultStore",
    "load_campaign",
    "run_campaign",
    "run_campaigns",
    "status_report",
]
